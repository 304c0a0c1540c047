// Injury criteria of crash testing (see the shared crash reference): HIC, the 3 ms criteria,
// Nij, the viscous criterion and BrIC. Times in s, accelerations in g, uniformly sampled.
#pragma once

#include <vector>

namespace occsim::post {

struct HicResult {
  double value = 0;
  double t1_s = 0;
  double t2_s = 0;
};

// Returns the head injury criterion: the maximum over every window t1 < t2 with
// t2 - t1 <= max_window_s of (t2 - t1) [ integral of a dt / (t2 - t1) ]^2.5, a the resultant
// acceleration in g (trapezoidal integral; negative window means are skipped).
HicResult hic(const std::vector<double>& t_s, const std::vector<double>& a_g, double max_window_s);

// Returns the regulatory (FMVSS 208) 3 ms value: the highest level that the acceleration
// exceeds for a cumulative duration of at least `duration_s` (0.003 s).
double cumulative_exceedance_g(const std::vector<double>& a_g, double sample_period_s,
                               double duration_s);

// Returns the highest level the acceleration stays above continuously for `duration_s`.
double continuous_exceedance_g(const std::vector<double>& a_g, double sample_period_s,
                               double duration_s);

struct NijIntercepts {
  double tension_N, compression_N, flexion_Nm, extension_Nm;
};

// Hybrid III 50th percentile male intercepts (FMVSS 208).
inline constexpr NijIntercepts kHybridIII50thMale{6806, 6160, 310, 135};

// Returns Nij: the maximum over time of Fz/Fzc + My/Myc for the quadrant each sample is in
// (tension Fz > 0, flexion My > 0), upper-neck loads at the occipital condyle.
double nij(const std::vector<double>& fz_N, const std::vector<double>& my_Nm,
           const NijIntercepts& c);

// Returns the viscous criterion (Lau & Viano 1986), m/s: the maximum over time of V(t) C(t), V the
// rate of chest deflection (m/s, central differences) and C the compression, deflection over
// chest depth.
double viscous_criterion_mps(const std::vector<double>& deflection_m,
                             const std::vector<double>& compression, double sample_period_s);

// BrIC's critical angular velocities about the head's x, y and z axes (rad/s): Takhounts et al.
// 2013, "Development of brain injury criteria (BrIC)", Stapp Car Crash Journal 57 (not among
// occsim's sources: check them against your protocol).
inline constexpr double kBricCritical_rad_s[3] = {66.25, 56.45, 42.87};

// Returns the brain injury criterion BrIC = sqrt(sum over the head's axes i of
// (max |w_i| / w_iC)^2), w_i the head's angular velocity about its own axis i (rad/s) and w_iC
// kBricCritical_rad_s; 0 for empty series.
double bric(const std::vector<double>& wx_rad_s, const std::vector<double>& wy_rad_s,
            const std::vector<double>& wz_rad_s);

}  // namespace occsim::post
