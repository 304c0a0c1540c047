#include "engine/joint_axis_inertia.h"

#include <algorithm>

#include "engine/joint_angles.h"

namespace occsim::engine {
namespace {

double about_axis(const body::SegmentModel& s, const Eigen::Vector3d& u, const Eigen::Vector3d& r) {
  return u.dot(s.principal_inertia_kg_m2.cwiseProduct(u)) +
         s.mass_kg * (r.squaredNorm() - u.dot(r) * u.dot(r));
}

}  // namespace

double joint_axis_inertia_kg_m2(const body::BodyModel& model, body::Joint j, int axis) {
  // a = P q with q about the child's axes of the zero pose: axis i is P^T e_i there.
  const Eigen::Vector3d u_child = anatomical_from_joint_coordinates(j).transpose().col(axis);
  const Eigen::Vector3d u_parent = zero_rotation(j) * u_child;
  const body::JointModel& jm = model.joint(j);
  const double child_share = model.is_terminal(jm.child) ? 2.0 : 1.0;
  return std::min(child_share * about_axis(model.segment(jm.child), u_child, jm.pivot_in_child_m),
                  about_axis(model.segment(jm.parent), u_parent, jm.pivot_in_parent_m));
}

}  // namespace occsim::engine
