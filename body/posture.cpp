#include "body/posture.h"

#include <cmath>
#include <stdexcept>

#include "body/units.h"

namespace occsim::body {

void Posture::set_degrees(Segment s, double elevation_deg, double azimuth_deg) {
  if (!is_movable(s))
    throw std::invalid_argument("segment " + std::string(name_of(s)) +
                                " is fixed to the torso in Hanavan's model");
  directions[index_of(s)] = {units::radians_from_degrees(elevation_deg),
                             units::radians_from_degrees(azimuth_deg)};
}

Eigen::Vector3d long_axis_in_body(const SegmentDirection& d) {
  const double s1 = std::sin(d.elevation_rad);
  return {s1 * std::sin(d.azimuth_rad), s1 * std::cos(d.azimuth_rad), std::cos(d.elevation_rad)};
}

Eigen::Matrix3d rotation_body_from_segment(const SegmentDirection& d) {
  const double s1 = std::sin(d.elevation_rad);
  const double c1 = std::cos(d.elevation_rad);
  const double s2 = std::sin(d.azimuth_rad);
  const double c2 = std::cos(d.azimuth_rad);
  Eigen::Matrix3d o;
  o << c2, s2 * c1, s2 * s1,  //
      -s2, c2 * c1, c2 * s1,  //
      0, -s1, c1;
  return o;
}

}  // namespace occsim::body
