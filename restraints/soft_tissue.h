// Soft tissue under a belt point (the chest under the shoulder belt, the abdomen under a lap belt
// that has ridden over the pelvis): the belt's point is massless and sinks into its segment by
// the deflection d (m) along the segment's depth axis until the tissue's resistance balances the
// belt's push on it:
//   loading (d at its largest so far):  F = K(d) + c dd/dt,  K through the loading table;
//   unloading (d below that largest, d_max):
//     F = max(0, K(d_max) - s (d_max - d)) + c dd/dt,  s = unloading_ratio K(d_max) / d_max,
//   so a ratio r dissipates 1 - 1/r of a linear loading's work (r = 3: 67 %); F >= 0 always.
// The chest's defaults are calibrated to the PMHS table-top diagonal-belt tests of Kent, Lessley
// and Sherwood 2004 (0.7-2.4 kN at 19-58 mm), not to the stiffer Hybrid III; the abdomen's to the
// PMHS belt-loading tests of Hardy, Schneider and Rouhana 2001 (docs/restraints.md).
// The viscous criterion uses C = d / depth_m (Lau & Viano: VC = max V(t) C(t)).
#pragma once

#include <utility>
#include <vector>

namespace occsim::restraints {

struct SoftTissueSpec {
  bool enabled = true;
  std::vector<double> deflection_m{};  // loading table, increasing
  std::vector<double> force_N{};
  double unloading_ratio = 3;   // unloading slope over the loading secant at d_max, >= 1
  double damping_Ns_per_m = 0;  // c, on the rate of deflection
  double depth_m = 0.2;         // the segment's depth (set from the body)
};

// Returns the chest's law: Kent 2004's belt loading (0.75, 1.55, 2.45 kN at 20, 40, 60 mm),
// unloading ratio 3, 300 N s/m.
SoftTissueSpec chest_tissue();
// Returns the abdomen's law: Hardy 2001's belt loading (1.0, 2.5, 5.0 kN at 40, 80, 120 mm, the
// last as the abdomen bottoms on the spine), unloading ratio 3, 500 N s/m.
SoftTissueSpec abdomen_tissue();

class SoftTissue {
 public:
  explicit SoftTissue(SoftTissueSpec spec) : spec_(std::move(spec)) {}
  // Returns the resisting force (N) at deflection d (m) reached from the last accepted
  // deflection over dt (s; 0: no rate term).
  double force_N(double deflection_m, double dt_s) const;
  // Accepts deflection d (m), reached over dt (s), as the state at the end of a step.
  void accept(double deflection_m, double dt_s);
  // Returns the last accepted deflection (m): how deep the belt's point or impactor's face sits.
  double deflection_m() const { return d_; }
  // Returns the tissue's own deflection s (m): where the load holds it; once the load has lifted
  // off (the accepted deflection below s), s comes back along the unloading line against the
  // damping, c ds/dt = -k_u (s - s_set), k_u = r K(d_max) / d_max, toward the set
  // s_set = d_max (1 - 1 / r) where the line reaches zero force: exponentially, with the time
  // constant c / k_u (2.6 ms for the chest pressed 30 mm), and instantly without damping. The law
  // has no recovery beyond the set.
  double surface_deflection_m() const { return s_; }
  // Returns the resisting force (N) at the last accepted deflection: the belt's normal load.
  double last_force_N() const { return f_; }
  const SoftTissueSpec& spec() const { return spec_; }

 private:
  // Returns K(d) through the loading table (linear from 0 and past the last point).
  double loading_N(double d) const;
  // Slope of the unloading line from the largest deflection so far, N/m.
  double unloading_slope_N_per_m() const;
  SoftTissueSpec spec_;
  double d_ = 0;      // last accepted deflection
  double d_max_ = 0;  // largest so far
  double s_ = 0;      // the tissue's own deflection (surface_deflection_m)
  double f_ = 0;      // force at d_
};

}  // namespace occsim::restraints
