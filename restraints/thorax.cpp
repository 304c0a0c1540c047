#include "restraints/thorax.h"

#include <algorithm>

#include "restraints/origin_curve.h"

namespace occsim::restraints {

double Thorax::loading_N(double d) const {
  return origin_curve(spec_.deflection_m, spec_.force_N, d);
}

double Thorax::force_N(double d, double dt_s) const {
  double elastic = 0;
  if (d >= d_max_) {
    elastic = loading_N(d);
  } else {
    const double peak = loading_N(d_max_);
    const double slope = spec_.unloading_ratio * peak / d_max_;
    elastic = std::max(0.0, peak - slope * (d_max_ - d));
  }
  const double viscous = dt_s > 0 ? spec_.damping_Ns_per_m * (d - d_) / dt_s : 0;
  return std::max(0.0, elastic + viscous);
}

void Thorax::accept(double d) {
  d_ = d;
  d_max_ = std::max(d_max_, d);
}

}  // namespace occsim::restraints
