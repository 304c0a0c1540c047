// The shape of an airbag as it unfolds (ATB's and early MADYMO's ellipsoid bags; docs/airbags.md):
// an ellipsoid fixed to the vehicle whose back stays on its module while it grows along the
// deployment direction. From firing, over unfold_s, the unfolded fraction is
//   s(tau) = 1 - (1 - tau)^2,  tau = (t - t_fire) / unfold_s in [0, 1]
// (the bag's front leaves the module fastest and slows to rest at full size); the depth semi-axis
// is s a, the two lateral ones (f0 + (1 - f0) s) b and (f0 + (1 - f0) s) c, f0 the folded bag's
// lateral fraction, and the centre lies s a ahead of the module. The free volume is
// 4/3 pi of their product, never less than the folded bag's volume.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace occsim::restraints {

struct AirbagShapeSpec {
  Eigen::Vector3d module_W_m = Eigen::Vector3d::Zero();  // centre of the bag's back, W
  Eigen::Vector3d deploy_W{-1, 0, 0};    // unit: toward the occupant (rearward in SAE axes)
  Eigen::Vector3d up_W{0, 0, -1};        // unit, normal to deploy_W: the bag's height axis
  double depth_semi_axis_m = 0.3;        // a, along deploy_W at full size
  double width_semi_axis_m = 0.3;        // b, along up_W x deploy_W
  double height_semi_axis_m = 0.25;      // c, along up_W
  double folded_lateral_fraction = 0.3;  // f0
  double fire_s = 0.015;
  double unfold_s = 0.03;
};

// The bag's ellipsoid at one instant.
struct AirbagEllipsoid {
  Eigen::Vector3d centre_W_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();  // columns: deploy, width, up axes in W
  Eigen::Vector3d semi_axes_m = Eigen::Vector3d::Zero();
  // Returns the volume (m^3).
  double volume_m3() const;
};

// Returns the unfolded fraction s in [0, 1] at time t (s).
double unfolded_fraction(const AirbagShapeSpec& spec, double t_s);
// Returns the bag's ellipsoid at time t (s) in W.
AirbagEllipsoid airbag_ellipsoid(const AirbagShapeSpec& spec, double t_s);
// Returns the bag's full volume (m^3): 4/3 pi a b c.
double full_volume_m3(const AirbagShapeSpec& spec);

}  // namespace occsim::restraints
