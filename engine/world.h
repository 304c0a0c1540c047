// The Bullet btMultiBody world of one articulated body (double precision, Featherstone).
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

namespace occsim::engine {

// Where the body starts: the base pose in W and every joint's rotation, at rest.
struct InitialPose {
  Eigen::Matrix3d R_W_base = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_W_base_m = Eigen::Vector3d::Zero();  // base centre of mass
  std::vector<Eigen::Matrix3d> R_PC;  // per link (entry 0 unused): child to parent rotation
};

// Returns the initial pose with the joints at these anatomical angles (rad, per body::Joint) and
// the base centre of mass at p_W_base_m with orientation R_W_base.
InitialPose initial_pose_from_angles(const Articulation& a,
                                     const std::array<Eigen::Vector3d, body::kJointCount>& angles,
                                     const Eigen::Matrix3d& R_W_base,
                                     const Eigen::Vector3d& p_W_base_m);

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
