// Hanavan's posture: two Euler angles per movable segment (1964, Fig. 12).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "body/segment.h"

namespace occsim::body {

// Direction of a movable segment relative to the torso. Elevation 0 hangs the segment straight
// down (+z of B); its long axis in B is (sin e sin a, sin e cos a, cos e), so elevation 90 with
// azimuth 0 points to the right (+y) and elevation 90 with azimuth 90 points forward (+x).
struct SegmentDirection {
  double elevation_rad = 0;  // THETA(I,1)
  double azimuth_rad = 0;    // THETA(I,2)
};

struct Posture {
  std::string name;
  std::string description;
  // One direction per segment; the head and torso entries stay zero (Hanavan does not move them).
  std::array<SegmentDirection, kSegmentCount> directions{};

  // Returns the segment's direction.
  const SegmentDirection& direction(Segment s) const { return directions[index_of(s)]; }
  // Sets the direction of a movable segment from angles in degrees.
  void set_degrees(Segment s, double elevation_deg, double azimuth_deg);
};

// Returns the unit long axis (segment frame z) of a segment with this direction, in B.
Eigen::Vector3d long_axis_in_body(const SegmentDirection& d);
// Returns the rotation from the segment frame to B, Hanavan's transformation matrix O of
// SUBROUTINE MODMOM: its third column is the long axis.
Eigen::Matrix3d rotation_body_from_segment(const SegmentDirection& d);

}  // namespace occsim::body
