// Support points of Hanavan's solids: the point of the solid farthest along a direction, which
// is the deepest point of the solid behind a plane facing the opposite way.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "body/solids.h"

namespace occsim::engine {

// Returns the point of the solid (solid frame, m) with the largest projection on direction d
// (solid frame, any length > 0).
Eigen::Vector3d support_point_m(const body::Solid& solid, const Eigen::Vector3d& d);

// Returns points around the rims of a solid's flat ends (elliptical cylinders and frusta: 16 per
// rim, solid frame, m), where a flat face or a straight side meets a plane; none for the
// ellipsoid and the sphere, whose support point is unique.
std::vector<Eigen::Vector3d> rim_points_m(const body::Solid& solid);

}  // namespace occsim::engine
