#include "restraints/airbag_shape.h"

#include <algorithm>
#include <cmath>

namespace occsim::restraints {

double AirbagEllipsoid::volume_m3() const {
  return 4.0 / 3.0 * M_PI * semi_axes_m.x() * semi_axes_m.y() * semi_axes_m.z();
}

double unfolded_fraction(const AirbagShapeSpec& spec, double t_s) {
  const double tau = std::clamp((t_s - spec.fire_s) / spec.unfold_s, 0.0, 1.0);
  return 1 - (1 - tau) * (1 - tau);
}

AirbagEllipsoid airbag_ellipsoid(const AirbagShapeSpec& spec, double t_s) {
  const double s = unfolded_fraction(spec, t_s);
  const double lateral = spec.folded_lateral_fraction + (1 - spec.folded_lateral_fraction) * s;
  AirbagEllipsoid e;
  e.semi_axes_m = {s * spec.depth_semi_axis_m, lateral * spec.width_semi_axis_m,
                   lateral * spec.height_semi_axis_m};
  e.R_WB.col(0) = spec.deploy_W;
  e.R_WB.col(1) = spec.up_W.cross(spec.deploy_W);
  e.R_WB.col(2) = spec.up_W;
  e.centre_W_m = spec.module_W_m + e.semi_axes_m.x() * spec.deploy_W;
  return e;
}

double full_volume_m3(const AirbagShapeSpec& spec) {
  return 4.0 / 3.0 * M_PI * spec.depth_semi_axis_m * spec.width_semi_axis_m *
         spec.height_semi_axis_m;
}

}  // namespace occsim::restraints
