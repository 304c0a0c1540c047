// Section loads at the joints and across a segment, from Newton-Euler free bodies of what lies
// distal to the cut, over one integration step. Bullet 3.24's joint feedback is wrong (it counts
// applied joint torques twice), so occsim computes them itself. At a joint, the free body is the
// subtree of the joint's child; one pass from the leaves to the root (the backward pass of
// recursive Newton-Euler) gives every joint at once:
//   F_k = m_k a_k - F_ext,k + sum_c F_c
//   M_k = I_k alpha_k + w_k x I_k w_k + r_k x (m_k a_k - F_ext,k) - M_ext,k
//         + sum_c (M_c + (p_c - p_k) x F_c)
// over the children c of link k, r_k from k's joint centre p_k to its centre of mass, (F_k, M_k)
// what the proximal side exerts on the distal body at p_k; joint torques inside the free body
// cancel. A mid-shaft section (a femur load cell) cuts a segment at its mid-length: the free body
// is the part beyond the cut (its mass and centroid from the segment's frustum, accelerating
// with the segment) and every segment distal to it; the segment's contact forces are taken to act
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

// Writes into `out` the load through the joint of every link (entry 0, the base, is zero) over
// the step that started in `before` with `loads` applied and produced accelerations accel_W
// (centres of mass) and alpha_W (angular); `out` keeps its room from call to call.
void joint_loads(const Articulation& a, const BodyState& before, const Loads& loads,
                 const std::vector<Eigen::Vector3d>& accel_W,
                 const std::vector<Eigen::Vector3d>& alpha_W, std::vector<SectionLoad>& out);

// Returns link k's joint load with its moment about another point of the child segment
// (point_in_child_m, child frame): M' = M + (p_joint - p) x F.
SectionLoad moved_to(const SectionLoad& load, const Articulation& a, int k,
                     const Eigen::Vector3d& point_in_child_m);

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
