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
#include "engine/initial_pose.h"

namespace occsim::engine {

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
