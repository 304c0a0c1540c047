// Support points and contact probes of Hanavan's solids.
//
// The support point of a solid along d is its point farthest along d: the deepest point of the
// solid behind a plane whose outward normal is -d. Contact probes sample a solid for contact
// with bounded faces: an elliptical cylinder or a frustum is the convex hull of its two end
// ellipses, so its deepest point along any direction lies on an end rim, but which part of a long
// segment lies over a face is only known from cross-sections along its length; the ellipsoid
// and the sphere are probed by their exact support point.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "body/solids.h"

namespace occsim::engine {

// Returns the point of the solid (solid frame, m) with the largest projection on direction d
// (solid frame, any length > 0).
Eigen::Vector3d support_point_m(const body::Solid& solid, const Eigen::Vector3d& d);

// A contact probe: a cross-section of the solid normal to its z axis (an ellipse), or the whole
// solid (its support point).
struct ContactProbe {
  bool whole_solid = false;
  double z_m = 0;            // the section's position along the solid's axis (solid frame)
  double semi_axis_x_m = 0;  // the section's semi-axes
  double semi_axis_y_m = 0;
  std::vector<Eigen::Vector3d> rim_m;  // points around the section (solid frame); none if whole
};

// Returns the probes of a solid: kContactSections cross-sections evenly spaced from end to end
// (with kRimPoints rim points each) for elliptical cylinders and frusta, the whole solid for
// the ellipsoid and the sphere. The sections of a solid are similar ellipses (one shape for the
// cylinder, circles for the frustum) whose size and place vary linearly from end to end.
std::vector<ContactProbe> contact_probes(const body::Solid& solid);

inline constexpr int kContactSections = 7;
inline constexpr int kRimPoints = 12;

// Returns the probe's point farthest along d (solid frame, m).
Eigen::Vector3d probe_support_m(const body::Solid& solid, const ContactProbe& probe,
                                const Eigen::Vector3d& d);

// Writes the point farthest along d of each of the solid's probes (contact_probes) into out
// (solid frame, m). Along similar sections whose size and place vary linearly, the farthest
// point is the same point of each ellipse scaled: it too varies linearly, from the first
// section's to the last's, so only the end sections are solved.
void probe_supports_m(const body::Solid& solid, const std::vector<ContactProbe>& probes,
                      const Eigen::Vector3d& d, Eigen::Vector3d* out);

// Returns the largest distance (m) from the solid's centroid to any of its points.
double bounding_radius_m(const body::Solid& solid);

}  // namespace occsim::engine
