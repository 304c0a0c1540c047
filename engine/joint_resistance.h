// Passive joint resistance: elastic torque about a neutral pose, end-of-range stops that stiffen
// exponentially past the range of motion and dissipate like tissue, viscous damping and smoothed
// Coulomb friction.
//
// With anatomical angles a (rad, see joint_angles.h) and per-axis limits [min, max], e_i is how
// far a_i lies past a limit. Each end of each axis resists with the end-of-range moment of the
// passive-moment literature (Anderson 1999's double exponential, per end):
//   S(e) = M_0 (exp(e / g) - 1)                     while S <= M_max,
//   S(e) = M_max + k_max (e - e_max)                 beyond (past the data: linear, k_max = S'),
// M_0 and g per end and axis, M_max per joint. The elastic part is the potential
// V(a) = sum_i (k_i (a_i - n_i)^2 / 2 + integral of S), so its torque on the child, in the
// child's frame, is -M^-T P^T dV/da (exactly conservative; a = P q, omega = M dq/dt, see
// joint_angles.h). Inside a stop the tissue is also
// viscous (Kelvin-Voigt): the stop's moment is max(0, S(e) + min(c_s(e), c_cap) de/dt) with
//   c_s(e) = tau (S'(e) - S'(0))   (= tau S(e) / g while S <= M_max),
// tau the stop's damping time: damping in proportion to the stiffness the tissue has gained since
// the limit (in the exponential part Hunt and Crossley's damping, 1975, in proportion to the
// elastic moment: S (1 + tau / g de/dt)), so a stop dissipates as hard as it is pressed, never
// pulls, and engages without a step. (With tau S'(e), the stiffness S'(0) = M_0 / g that the
// exponential starts with at the limit gave a step of tau S'(0) de/dt as the limit was crossed:
// 89 N m at the neck's flexion limit in Forman's standard belt, crossed at 33 rad/s.)
// c_cap = I / dt - c (I the axis's inertia, dt the step, c the joint's damping) caps the tissue
// damping where an explicit step would overshoot; there the stop is already damped
// 1 / (2 w dt) times critically (w = sqrt(S' / I) the stop's frequency: about 5 for a shank's
// twist at 1e-4 s), and more damping would change its motion little.
// Added to all of it: -c w - f w / sqrt(|w|^2 + w_s^2) with w the child's angular velocity
// relative to the parent in the child frame.
//
// Coupled ranges. A limit may move with another axis's angle a_j: L(a_j) = L_0 + s(a_j), s
// rising linearly from 0 to its full shift between two angles of a_j and held beyond them (the
// shoulder's adduction limit widens as the arm flexes forward, where it can cross the chest).
// The stop's potential then depends on a_j through e = L(a_j) - a_i (at a min; a_i - U(a_j) at a
// max), so with F = max(0, S(e) + c_s(e) de/dt) it acts on both angles: Q = -F grad e, i.e.
// Q_i = +F and Q_j = -F L' at a min, Q_i = -F and Q_j = +F U' at a max. The elastic part stays
// the gradient of a potential (no work round a closed path), and the viscous part dissipates:
// Q . da/dt = -F de/dt.
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>

#include "body/body_model.h"
#include "body/segment.h"

namespace occsim::engine {

// One end of an axis's range: S(e) = moment_Nm (exp(e / growth_rad) - 1).
struct StopEnd {
  double moment_Nm = 0;        // M_0
  double growth_rad = 0.0873;  // g: the angle over which the moment grows e-fold
};

// How one end of an axis's range moves with another axis's angle: by shift_rad * t, t rising
// linearly from 0 at from_rad to 1 at to_rad of that angle (from_rad < to_rad), held beyond.
struct LimitShift {
  int axis = -1;  // the other axis (kFlexion, kAbduction, kTwist); -1: the limit stays put
  double from_rad = 0;
  double to_rad = 0;
  double shift_rad = 0;
  // Returns the limit's rate along the ramp (rad per rad of the other axis).
  double slope() const { return shift_rad / (to_rad - from_rad); }
};

struct AxisResistance {
  double min_rad = 0;               // range-of-motion limit (anatomical angle)
  double max_rad = 0;               // range-of-motion limit (anatomical angle)
  double neutral_rad = 0;           // angle of zero elastic torque
  double stiffness_Nm_per_rad = 0;  // elastic stiffness about the neutral angle
  std::array<StopEnd, 2> stop;      // at min, at max
  // The most tissue damping c_s(e) the stops may have about this axis (N m s/rad): what an
  // explicit step holds for the axis's inertia (joint_axis_inertia.h), set with the body and the
  // time step (with_stop_damping_caps); unbounded by default.
  double stop_damping_cap_Nms_per_rad = std::numeric_limits<double>::infinity();
  std::array<LimitShift, 2> shift{};  // how the limits move with another axis: at min, at max
};

struct JointResistance {
  std::array<AxisResistance, 3> axes;  // flexion, abduction, twist
  double damping_Nms_per_rad = 0;      // viscous, on the relative angular velocity
  double friction_Nm = 0;              // Coulomb-like, smoothed below friction_speed_rad_per_s
  double friction_speed_rad_per_s = 0.05;
  double stop_max_moment_Nm = 200;     // M_max: beyond it a stop stiffens no more
  double stop_damping_time_s = 0.005;  // tau
  // The joint centre's slide along the parent's x, y, z (articulation.h), engine/joint_slides.h:
  // F_i = -k_i s_i - c_i ds_i/dt; k_i = 0: no slide along that axis (a fixed centre).
  Eigen::Vector3d slide_stiffness_N_per_m = Eigen::Vector3d::Zero();  // k
  Eigen::Vector3d slide_damping_Ns_per_m = Eigen::Vector3d::Zero();   // c
};

// Returns a stop's moment S(e) (N m) at penetration e >= 0 past its limit (rad).
double stop_moment_Nm(const StopEnd& end, double max_moment_Nm, double e_rad);
// Returns a stop's stiffness S'(e) (N m/rad) at penetration e >= 0 (rad).
double stop_stiffness_Nm_per_rad(const StopEnd& end, double max_moment_Nm, double e_rad);
// Returns a stop's tissue damping c_s(e) = tau (S'(e) - S'(0)) (N m s/rad) at penetration
// e >= 0 (rad), tau = damping_time_s, before any cap.
double stop_damping_Nms_per_rad(const StopEnd& end, double max_moment_Nm, double damping_time_s,
                                double e_rad);

// A range limit at given anatomical angles: where it is (rad) and how fast it moves with the
// angle of the axis it follows (rad/rad; 0 where it does not move).
struct RangeLimit {
  double limit_rad = 0;
  double slope = 0;
};
// Returns the limit of an axis's range at its end `end` (0: min, 1: max) at anatomical angles a.
RangeLimit range_limit(const AxisResistance& axis, int end, const Eigen::Vector3d& a_rad);

// The factors of equal-stress, equal-velocity similarity (below) for a body mass_ratio times as
// heavy: lengths and times by L = mass_ratio^(1/3), moments by L^3, damping by L^4.
struct SimilarityScale {
  double length = 1;   // L
  double moment = 1;   // L^3, the mass ratio
  double damping = 1;  // L^4
};
// Returns the similarity factors for a body mass_ratio times as heavy.
SimilarityScale similarity_scale(double mass_ratio);

// Returns r for a body mass_ratio times as heavy as the one r was set for, geometrically similar
// at the same density (lengths times L = mass_ratio^(1/3)) and loaded to the same stresses at the
// same speeds (the equal-stress, equal-velocity scaling of impact biomechanics: Eppinger, Marcus
// and Morgan 1984; Mertz 1984). Times scale by L and moments by L^3 (a stress times an area times
// a lever), so stiffnesses (N m/rad), stop moments M_0 and M_max and friction (N m) by L^3, damping
// (N m s/rad) by L^4, the stops' damping time by L and the friction's smoothing speed by 1 / L;
// angles are unchanged; a slide's stiffness (N/m: a force, L^2, per length) by L and its damping
// (N s/m) by L^2. A joint's free oscillation about a segment scaled alike then takes L times
// as long with the same damping ratio.
JointResistance scaled_joint_resistance(const JointResistance& r, double mass_ratio);

// Returns the generalized moments (N m) on the anatomical angles a with rates a_dot: the elastic
// moment -k (a - n) plus each stop's moment, damping included.
Eigen::Vector3d anatomical_moment_Nm(const JointResistance& r, const Eigen::Vector3d& a_rad,
                                     const Eigen::Vector3d& a_dot_rad_s);

// Returns the inertia (kg m^2) the stop at end `end` (0: min, 1: max) of an axis of joint j acts
// against: the axis's own I_i (joint_axis_inertia.h) or, for a limit that follows axis j with
// slope s, 1 / (1 / I_i + s^2 / I_j): such a stop pushes along the gradient of e, (1, -s) over
// (a_i, a_j) up to sign, and an explicit step holds its stiffness k while
// k dt^2 (1 / I_i + s^2 / I_j) stays within the limit.
double stop_inertia_kg_m2(const body::BodyModel& model, body::Joint j, const JointResistance& r,
                          int axis, int end);

// Returns the joints' resistance with each axis's stop damping capped for explicit steps of
// dt (s): c_cap = I / dt - damping, I the least of its stops' inertias (stop_inertia_kg_m2), not
// below 0.
std::array<JointResistance, body::kJointCount> with_stop_damping_caps(
    std::array<JointResistance, body::kJointCount> r, const body::BodyModel& model, double dt_s);

// Returns the resistance torque on the child segment, in the child frame (N m), for joint
// coordinates q, their rates' map M(q)^-1 (JointState::q_rate_from_w) and relative angular
// velocity omega (child frame, rad/s).
Eigen::Vector3d resistance_torque_child_Nm(body::Joint j, const JointResistance& r,
                                           const Eigen::Vector3d& q_rad,
                                           const Eigen::Matrix3d& q_rate_from_w,
                                           const Eigen::Vector3d& omega_rel_child_rad_s);

// Returns the largest viscous coefficient (N m s/rad) the joint presents to the integrator
// outside its stops: damping plus friction over its smoothing speed.
double effective_damping_Nms_per_rad(const JointResistance& r);

}  // namespace occsim::engine
