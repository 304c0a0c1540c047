// ISO/TS 18571:2014 objective rating of a simulated signal C(t) against a reference T(t), both
// sampled at the same instants over the evaluation interval (N samples, step dt):
//   corridor   Z: per sample 1 inside the inner corridor |C - T| < a0 Tmax, 0 outside the outer
//                 one |C - T| > b0 Tmax, ((b0 Tmax - |C - T|) / ((b0 - a0) Tmax))^kZ between;
//                 Z is their mean (Tmax = max |T|, over the unshifted signals);
//   phase      EP: C is shifted against T by n samples, |n| <= eps_P N, to the n that maximises
//                 the correlation coefficient of the overlapping parts; EP = ((eps_P - |n|/N) /
//                 eps_P)^kP;
//   magnitude  EM: the overlapping parts after the shift, aligned by dynamic time warping (local
//                 cost |C_i - T_j|, steps (1,0), (0,1), (1,1), within a band of eps_P N samples),
//                 e = ||C_w - T_w|| / ||T_w|| over the warping path; EM = ((eps_M - e) / eps_M)^kM,
//                 0 beyond eps_M;
//   slope      ES: e = ||C' - T'|| / ||T'|| of the shifted parts' forward differences;
//                 ES = ((eps_S - e) / eps_S)^kS, 0 beyond eps_S;
//   rating     R = wZ Z + wP EP + wM EM + wS ES, graded excellent (R > 0.94), good (> 0.80),
//                 fair (> 0.58) or poor.
// The constants are the standard's (its clauses 5.2-5.6 and Table 1, as we read them; the
// standard is not among occsim's sources: check them against your copy). The standard smooths
// the derivatives before the slope error; occsim does not (a 9-point moving average there would
// change ES by a few per cent for signals sampled well above their content).
// The rating is not symmetric: the corridors, e and the slope error are relative to the
// reference; the phase shift is.
#pragma once

#include <string>
#include <vector>

namespace occsim::post {

struct RatingConstants {
  double inner_corridor = 0.05;      // a0, of max |T|
  double outer_corridor = 0.5;       // b0
  double corridor_exponent = 2;      // kZ
  double max_phase_shift = 0.2;      // eps_P, of the interval
  double phase_exponent = 1;         // kP
  double max_magnitude_error = 0.5;  // eps_M
  double magnitude_exponent = 1;     // kM
  double max_slope_error = 2.0;      // eps_S
  double slope_exponent = 1;         // kS
  double corridor_weight = 0.4, phase_weight = 0.2, magnitude_weight = 0.2, slope_weight = 0.2;
};

struct Rating {
  double corridor = 0;
  double phase = 0;
  double magnitude = 0;
  double slope = 0;
  double overall = 0;
  int shift_samples = 0;  // n: C(t + n dt) matches T(t)
  std::string grade;      // excellent, good, fair, poor
};

// Returns the rating of `simulation` against `reference` (same length >= 3, same instants).
Rating objective_rating(const std::vector<double>& simulation, const std::vector<double>& reference,
                        const RatingConstants& k = {});

// Returns the grade of an overall rating: "excellent", "good", "fair" or "poor".
std::string grade_of(double overall);

// Returns y(t) at each of `at_s` by linear interpolation between the samples (t_s increasing);
// instants outside [t_s.front(), t_s.back()] take the end values.
std::vector<double> resampled(const std::vector<double>& t_s, const std::vector<double>& y,
                              const std::vector<double>& at_s);

}  // namespace occsim::post
