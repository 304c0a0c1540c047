// The uniform solids of Hanavan's segments and their mass properties.
//
// Each solid is described in its own frame: origin at its centroid, z along its axis of
// revolution (pointing from the proximal to the distal end for limbs, downward for the head and
// torso), x forward and y to the right in the reference standing pose.
#pragma once

#include <Eigen/Core>
#include <string_view>
#include <variant>

namespace occsim::body {

// Ellipsoid with semi-axes along x, y, z; Hanavan's head has a = b (Eq. 2).
struct Ellipsoid {
  double semi_axis_x_m = 0;
  double semi_axis_y_m = 0;
  double semi_axis_z_m = 0;
};

// Right elliptical cylinder along z, Hanavan's upper and lower torso (Eq. 3, 4).
struct EllipticalCylinder {
  double semi_axis_x_m = 0;  // half depth
  double semi_axis_y_m = 0;  // half breadth
  double length_m = 0;
};

// Sphere, Hanavan's hand (Eq. 5).
struct Sphere {
  double radius_m = 0;
};

// Frustum of a right circular cone along z: the proximal end (larger for Hanavan's limbs) has
// radius R, the distal end RR (Eq. 6-11, Appendix C).
struct Frustum {
  double proximal_radius_m = 0;  // R
  double distal_radius_m = 0;    // RR
  double length_m = 0;           // SL
};

using Solid = std::variant<Ellipsoid, EllipticalCylinder, Sphere, Frustum>;

// Returns the solid's kind as a word for reports ("ellipsoid", "elliptical_cylinder", ...).
std::string_view kind_name(const Solid& solid);
// Returns the solid's volume in m^3.
double volume_m3(const Solid& solid);
// Returns the solid's extent along its z axis in metres (Hanavan's SL; 2R for head and hand).
double axial_length_m(const Solid& solid);
// Returns the distance in metres from the solid's proximal (top) end to its centroid along z
// (Hanavan's Y = ETA * SL).
double centroid_from_proximal_end_m(const Solid& solid);
// Returns the principal moments of inertia about the centroid, along the solid frame's x, y, z
// axes, of the solid filled uniformly with this mass (kg*m^2).
Eigen::Vector3d principal_inertia_kg_m2(const Solid& solid, double mass_kg);

// A solid's dimensions in Hanavan's names: R (larger or vertical/lateral radius), RR (smaller or
// depth radius) and SL (length), in metres.
struct HanavanDimensions {
  double r_m = 0;
  double rr_m = 0;
  double sl_m = 0;
};
// Returns the solid's dimensions as Hanavan names them (Eq. 2a-10b).
HanavanDimensions hanavan_dimensions(const Solid& solid);

// Returns Hanavan's ETA for a frustum with radius ratio mu = RR/R (Eq. 11d): centroid distance
// from the R end as a fraction of the length.
double frustum_centroid_fraction(double radius_ratio);
// Returns the radius ratio mu = RR/R that puts a frustum's centroid at fraction eta of its length
// from the R end: the root of Eq. 11d that Hanavan uses for the foot (eta = .429).
double frustum_radius_ratio_for_centroid(double centroid_fraction);

}  // namespace occsim::body
