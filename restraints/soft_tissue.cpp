#include "restraints/soft_tissue.h"

#include <algorithm>
#include <cmath>

#include "restraints/origin_curve.h"

namespace occsim::restraints {

SoftTissueSpec chest_tissue() { return {true, {0.02, 0.04, 0.06}, {750, 1550, 2450}, 3, 300, 0.2}; }

SoftTissueSpec abdomen_tissue() {
  return {true, {0.04, 0.08, 0.12}, {1000, 2500, 5000}, 3, 500, 0.2};
}

double SoftTissue::loading_N(double d) const {
  return origin_curve(spec_.deflection_m, spec_.force_N, d);
}

double SoftTissue::unloading_slope_N_per_m() const {
  return spec_.unloading_ratio * loading_N(d_max_) / d_max_;
}

double SoftTissue::force_N(double d, double dt_s) const {
  double elastic = 0;
  if (d >= d_max_) {
    elastic = loading_N(d);
  } else {
    elastic = std::max(0.0, loading_N(d_max_) - unloading_slope_N_per_m() * (d_max_ - d));
  }
  const double viscous = dt_s > 0 ? spec_.damping_Ns_per_m * (d - d_) / dt_s : 0;
  return std::max(0.0, elastic + viscous);
}

void SoftTissue::accept(double d, double dt_s) {
  f_ = force_N(d, dt_s);
  d_ = d;
  d_max_ = std::max(d_max_, d);
  if (d >= s_ || d_max_ <= 0) {
    s_ = d;
    return;
  }
  // Lifted off: the exact solution of c ds/dt = -k_u (s - s_set) over the step.
  const double set_m = d_max_ * (1 - 1 / spec_.unloading_ratio);
  const double k_u = unloading_slope_N_per_m();
  const double c = spec_.damping_Ns_per_m;
  const double decay = c > 0 && dt_s > 0 ? std::exp(-k_u * dt_s / c) : 0;
  s_ = std::max(d, set_m + (std::max(s_, set_m) - set_m) * decay);
}

}  // namespace occsim::restraints
