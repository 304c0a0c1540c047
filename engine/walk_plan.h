// Huston's walking by inverse dynamics (Principles of Biomechanics, 15.4; Abdelnour, Passerello
// and Huston, ASME 75-WA/Bio-4, 1975): "with a knowledge of the kinematics, we are able to
// calculate the foot, ankle, knee, and hip forces". The hips, knees and ankles follow the gait
// (engine/gait_cycle.h), every other joint its prescribed target, and the lower torso keeps its
// orientation. What the feet set is the lower torso's path and the floor's reaction:
//
// Stance. The right foot is on the floor for the fraction [0, toe_off) of its stride (heel strike
// at t = 0), the left half a stride later; toe_off > 1/2 gives two double supports a stride.
// Each foot carries a share s_i of the floor's reaction (s_R + s_L = 1): all of it in single
// support; in double support the trailing foot hands its share to the leading one along
// s_trail = s0 (1 - S(tau)), S(tau) = 6 tau^5 - 15 tau^4 + 10 tau^3 (C2: continuous
// accelerations), tau running 0 to 1 from the leading foot's heel strike to the trailing foot's
// toe-off (Ren, Jones and Howard, J Biomech 41, 2008, split double support by such a smooth
// transition); s0 = 1, or 1/2 in the double support the run starts standing in.
//
// Path. With the lower torso at the origin, foot i's lowest point (largest W z: z points down)
// lies at z_i(t) and its contact point c_i, a point of the foot, moves at u_i(t) relative to
// the lower torso. The lower torso's centre of mass then follows
//   z(t) = z_floor - sum_i s_i z_i(t)           (the stance feet on the floor),
//   dx/dt = -sum_i s_i u_i,x(t), x(0) = x_0     (their contact points do not slide forward),
//   y(t) = y_0 + r(t / T) u(t / T)               (the gait's sideways sway, engine/gait_cycle.h),
// the orientation held. Where the gait is not consistent with two feet on the floor (in
// double support the two cannot both be still), the shares weigh what each foot asks. A rigid
// foot whose lowest point jumps (from the heel to the forefoot as it rolls flat) would kink the
// path; the path is smoothed by a Gaussian of path_smoothing_s, as soft tissue and a shoe do.
//
// Reaction. The whole body's motion follows by forward kinematics; central differences over dt
// give every segment's acceleration a_k and the angular momentum about W's origin O,
// L = sum_k (p_k x m_k v_k + I_k,W w_k). The floor's resultant on the body is
//   F = sum_k m_k (a_k - g),   M_O = dL/dt - sum_k p_k x m_k g,
// one force through the centre of pressure c on the floor (c_z = z_floor) with a free moment
// tau about W z:  c_x = (z_floor F_x - M_y) / F_z,  c_y = (M_x + z_floor F_y) / F_z,
// tau = M_z - (c_x F_y - c_y F_x). Foot i carries s_i F and s_i tau at c_i = (x_i + dx, y_i,
// z_floor), (x_i, y_i) its lowest point, dx = c_x - sum_i s_i x_i, x kept between the ends of
// the foot's sole (the lowest points of its heel and toe rims), and what that clamp leaves of
// c_x - sum_i s_i x moved onto the feet that have room, the more loaded first: in single
// support the stance foot's centre of pressure is c (forward) where c is under the foot, under
// the foot sideways.
// What moment is left (c beyond the sole; c_y not at sum_i s_i y_i) the lower torso's upright
// hold supplies (engine/walking_ground.h), as the residual moments of inverse-dynamics gait
// analysis do (the prescribed motion asks for more than the feet can give).
//
// Sway. A walker keeps his balance sideways by swaying over the stance foot. The sway u is the
// periodic solution of the linear inverted pendulum (Kajita et al., IROS 2001),
//   u - (h / g) d2u/dt2 = p(t) = sum_i s_i(t) y_i,
// h the standing centre of mass's height above the floor and y_i each foot's sideways place
// relative to it: its centre of pressure then runs under the stance foot. Over a stride's
// Fourier series, U_k = P_k / (1 + (h / g) w_k^2), w_k = 2 pi k / T.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "engine/articulation.h"
#include "engine/maneuver.h"

namespace occsim::engine {

struct WalkPlanSpec {
  double stride_s = 1.1;          // the gait's stride time
  double toe_off_fraction = 0.6;  // each foot's stance: [0, toe_off) of its stride, in (1/2, 1)
  double floor_z_W_m = 0;         // the floor: the plane z = floor_z of W (z down)
  double duration_s = 0;          // the plan covers [0, duration] (and 0.1 s beyond)
  double dt_s = 1e-3;             // its sample interval
  // The path is smoothed by a Gaussian of this standard deviation: the heel pad and the shoe
  // (7-10 mm of compression at a body weight) spread over some 20-40 ms what a rigid foot does
  // in an instant when its lowest point jumps from heel to sole (0: rigid).
  double path_smoothing_s = 0.01;
  Eigen::Vector3d gravity_W_mps2 = Eigen::Vector3d::Zero();
};

// The plan at one instant. Index 0 is the right foot, 1 the left.
struct WalkSample {
  Eigen::Vector3d p_base_W_m = Eigen::Vector3d::Zero();  // the lower torso's centre of mass
  std::array<double, 2> share{};                         // of the floor's reaction, per foot
  std::array<Eigen::Vector3d, 2> force_W_N{};            // the floor's force on each foot
  std::array<Eigen::Vector3d, 2> cop_W_m{};              // where it acts, on the floor
  std::array<double, 2> free_moment_Nm{};                // about W z, on each foot
  std::array<double, 2> gap_m{};  // each foot's lowest point above the floor (< 0: in it)
};

struct WalkPlan {
  double dt_s = 1e-3;
  std::vector<WalkSample> samples;  // at t = i dt
  // Returns the plan at t (s), linear between samples, the first sample before t = 0 and the
  // last after the end.
  WalkSample at(double t_s) const;
};

// Returns each foot's share (right, left) of the floor's reaction at t (s): the stance rule
// above; before t = 0 the feet share the weight equally.
std::array<double, 2> stance_shares(double t_s, double stride_s, double toe_off_fraction);

// Returns the gait with the sway that keeps its centre of pressure under its feet (above, at
// `samples` fractions of the stride) and the standing legs' length (hip joint to sole), for the
// body standing at `standing_angles_rad` with its lower torso at orientation R_W_base.
GaitTable swaying_gait(GaitTable gait, const body::BodyModel& model, const Articulation& a,
                       const std::array<Eigen::Vector3d, body::kJointCount>& standing_angles_rad,
                       const Eigen::Matrix3d& R_W_base, const WalkPlanSpec& spec,
                       std::size_t samples = 200);

// Returns the plan of a body walking with `motion` (its driven joints at their targets, the
// others at initial_angles_rad), its lower torso at orientation R_W_base, starting with its
// centre of mass at x_0, y_0 of p_W_base_start_m (z from the floor).
WalkPlan plan_walk(const body::BodyModel& model, const Articulation& a,
                   const PrescribedMotion& motion,
                   const std::array<Eigen::Vector3d, body::kJointCount>& initial_angles_rad,
                   const Eigen::Matrix3d& R_W_base, const Eigen::Vector3d& p_W_base_start_m,
                   const WalkPlanSpec& spec);

}  // namespace occsim::engine
