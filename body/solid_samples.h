// A solid's surface and volume as samples, for loads spread over a segment (airbag pressure,
// restraints/airbag.h): surface patches (midpoint rule on the solid's parametrisation: point,
// outward unit normal, area) and volume cells (centres of a cubic grid inside the solid, their
// volumes scaled so that they sum to the solid's exact volume). In the solid's frame (solids.h).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "body/solids.h"

namespace occsim::body {

struct SurfacePatch {
  Eigen::Vector3d p_m;
  Eigen::Vector3d normal;  // outward, unit
  double area_m2 = 0;
};

struct VolumeCell {
  Eigen::Vector3d p_m;
  double volume_m3 = 0;
};

// A run of consecutive samples (kSampleGroup of them, fewer at the end) and a sphere holding
// their points: what lies wholly outside a region can be passed over group by group.
struct SampleGroup {
  std::size_t first = 0, count = 0;
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  double radius_m = 0;
};
inline constexpr std::size_t kSampleGroup = 32;

struct SolidSamples {
  std::vector<SurfacePatch> surface;
  std::vector<VolumeCell> volume;
  std::vector<SampleGroup> surface_groups, volume_groups;  // over surface and volume, in order
};

// Returns whether point p (solid frame, m) lies inside or on the solid.
bool solid_contains(const Solid& solid, const Eigen::Vector3d& p_m);

// Returns patches of about patch_spacing_m across and cells cell_spacing_m on a side covering the
// solid.
SolidSamples solid_samples(const Solid& solid, double patch_spacing_m, double cell_spacing_m);

}  // namespace occsim::body
