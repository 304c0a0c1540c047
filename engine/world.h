// The Bullet btMultiBody world of one articulated body (double precision, Featherstone).
// Each link's joint is a Bullet spherical joint; a sliding joint (articulation.h) is, before it,
// a chain of Bullet prismatic joints along the parent's axes it slides on, each onto a sliver of
// mass at the joint centre, driven by Loads::joint_slide_force_P_N.
//
// It owns every Bullet object; the rest of occsim sees BodyState and Loads only. Bullet's own
// damping, velocity clamp, sleeping and gravity are switched off: every force comes from a
// force element through Loads (see docs/engine.md and shared platform facts).
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "body/body_model.h"
#include "engine/articulation.h"
#include "engine/body_state.h"
#include "engine/initial_pose.h"

namespace occsim::engine {

// The world's exact dynamic state, as Bullet holds it: the base's pose and velocity, every
// joint's position (a quaternion, child to parent) and velocity, and the continuous joint
// angles of BodyState (which remember their branch). Restoring it goes on bit for bit.
struct WorldSnapshot {
  Eigen::Vector3d p_W_base_m = Eigen::Vector3d::Zero();          // base centre of mass, W
  Eigen::Vector4d q_base_W_xyzw{0, 0, 0, 1};                     // Bullet's world-to-base rotation
  Eigen::Vector3d w_W_base_rad_s = Eigen::Vector3d::Zero();      // base angular velocity, W
  Eigen::Vector3d v_W_base_mps = Eigen::Vector3d::Zero();        // base velocity, W
  std::vector<Eigen::Vector4d> q_joint_xyzw;   // per link (entry 0 unused): Bullet joint position
  std::vector<Eigen::Vector3d> qdot_rad_s;     // per link: Bullet joint velocity (child frame)
  std::vector<Eigen::Vector3d> angles_rad;     // per link: JointState::q_rad
  std::vector<Eigen::Vector3d> slide_P_m;      // per link: JointState::slide_P_m
  std::vector<Eigen::Vector3d> slide_rate_P_mps;  // per link: JointState::slide_rate_P_mps
};

class World {
 public:
  // Builds the multibody of `a` with the model's solids as colliders (none if !with_colliders).
  World(const body::BodyModel& model, Articulation a, const InitialPose& pose, double time_step_s,
        bool with_colliders);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Returns the current state (updated by step()).
  const BodyState& state() const { return state_; }
  // Returns the articulation the world was built from.
  const Articulation& articulation() const { return articulation_; }
  // Returns the time step (s).
  double time_step_s() const { return time_step_s_; }
  // Applies the loads for one time step, advances the dynamics and refreshes the state.
  void step(const Loads& loads);
  // Sets the clock (s): later steps count from it.
  void set_time(double t_s);
  // Returns the exact dynamic state (see WorldSnapshot).
  WorldSnapshot snapshot() const;
  // Puts the world in a snapshot taken from a world of the same articulation, at time t_s (a
  // slide along an axis a joint does not slide on is not read).
  void restore(const WorldSnapshot& s, double t_s);

 private:
  struct Bullet;
  void refresh_state();

  Articulation articulation_;
  double time_step_s_;
  std::unique_ptr<Bullet> bullet_;
  BodyState state_;
  bool has_state_ = false;  // joint angles continue from the previous state
  long steps_ = 0;
  double time_origin_s_ = 0;
};

}  // namespace occsim::engine
