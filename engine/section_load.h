// Section loads at a joint (upper neck, lumbar spine) from a Newton-Euler free body of the
// segments distal to it, over one integration step. Bullet 3.24's joint feedback is wrong (it
// counts applied joint torques twice), so occsim computes them itself:
//   F = sum_i m_i a_i - sum_i F_ext,i
//   M = sum_i (I_i alpha_i + w_i x I_i w_i + r_i x m_i a_i) - sum_i (M_ext,i + r_i x F_ext,i)
// with r_i from the joint centre to segment i's centre of mass. F and M are what the proximal
// side exerts on the distal body at the joint centre; joint torques inside the free body cancel.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "engine/articulation.h"
#include "engine/body_state.h"

namespace occsim::engine {

struct SectionLoad {
  Eigen::Vector3d force_N;    // on the distal body, in the frame of the joint's child segment
  Eigen::Vector3d moment_Nm;  // about the joint centre, same frame
};

// Returns the load through the joint of link k over the step that started in `before` with
// `loads` applied and produced accelerations accel_W (centres of mass) and alpha_W (angular);
// moments are taken about `point_in_child_m` (child frame), the joint centre by default.
SectionLoad section_load(const Articulation& a, int k, const BodyState& before, const Loads& loads,
                         const std::vector<Eigen::Vector3d>& accel_W,
                         const std::vector<Eigen::Vector3d>& alpha_W,
                         const std::optional<Eigen::Vector3d>& point_in_child_m = std::nullopt);

}  // namespace occsim::engine
