// Section loads at a joint (upper neck, lumbar spine) from a Newton-Euler free body of the
// segments distal to it, over one integration step. Bullet 3.24's joint feedback is wrong (it
// counts applied joint torques twice), so occsim computes them itself:
//   F = sum_i m_i a_i - sum_i F_ext,i
//   M = sum_i (I_i alpha_i + w_i x I_i w_i + r_i x m_i a_i) - sum_i (M_ext,i + r_i x F_ext,i)
// with r_i from the joint centre to segment i's centre of mass. F and M are what the proximal
// side exerts on the distal body at the joint centre; joint torques inside the free body cancel.
// A mid-shaft section (a femur load cell) cuts a segment at its mid-length: the free body is
// the part beyond the cut (its mass and centroid from the segment's frustum, accelerating with
// the segment) and every segment distal to it; the segment's contact forces are taken to act
// beyond the cut (at the knee end, where a knee bolster loads a thigh).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "body/body_model.h"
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

// A cut across a segment at its mid-length: the mass beyond it and that part's centre of mass.
struct MidShaftCut {
  int link = -1;
  double distal_mass_kg = 0;
  Eigen::Vector3d p_distal_com_m;  // in the segment frame
};

// Returns the mid-length cut of segment s (a frustum: Hanavan's limbs) of link a.link_of(s).
MidShaftCut mid_shaft_cut(const body::BodyModel& model, const Articulation& a, body::Segment s);

// Returns the force (N, in the segment's frame) that the part before the cut exerts on the part
// beyond it over the step, g_field_W being the field acceleration every segment carried
// (gravity minus the frame's acceleration, in loads.force_W_N).
Eigen::Vector3d mid_shaft_force_N(const Articulation& a, const MidShaftCut& cut,
                                  const BodyState& before, const Loads& loads,
                                  const std::vector<Eigen::Vector3d>& accel_W,
                                  const std::vector<Eigen::Vector3d>& alpha_W,
                                  const Eigen::Vector3d& g_field_W_mps2);

}  // namespace occsim::engine
