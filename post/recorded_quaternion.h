// A segment's orientation as the recorder writes it: a unit quaternion (w, x, y, z) taking the
// segment frame S to W (channels <segment>_qw, _qx, _qy, _qz). The rotation matrix is the
// standard one of a unit quaternion (Shoemake 1985), and the product composes rotations:
// (a b) v = a (b v).
#pragma once

#include <array>

namespace occsim::post {

struct RecordedQuaternion {
  double w, x, y, z;
};

// Returns a b: the rotation b, then a.
inline RecordedQuaternion product(const RecordedQuaternion& a, const RecordedQuaternion& b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

// Returns R_WS, row by row, of a unit quaternion q: its columns are the segment's axes in W.
inline std::array<std::array<double, 3>, 3> rotation_WS(const RecordedQuaternion& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

}  // namespace occsim::post
