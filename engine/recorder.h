// Samples a run into channels: per segment position, orientation, velocity, angular velocity
// and acceleration (W frame); per joint anatomical angles and applied torques; whole-body
// centre of mass, linear and angular momentum about it and kinetic energy.
#pragma once

#include "engine/articulation.h"
#include "engine/body_state.h"
#include "engine/channels.h"

namespace occsim::engine {

// Which groups of channels a run records.
struct ChannelGroups {
  bool segments = true;
  bool joints = true;
  bool whole_body = true;
};

class Recorder {
 public:
  // Prepares the channel names of an articulation for the chosen groups.
  Recorder(const Articulation& a, ChannelGroups groups);
  // Appends one sample. accel_W_mps2 holds each link's centre-of-mass acceleration over the last
  // step; joint_torque_C_Nm the joint torques applied in it.
  void sample(const BodyState& s, const std::vector<Eigen::Vector3d>& accel_W_mps2,
              const Loads& loads);
  // Replaces the accelerations of the last sample (for t = 0, known only after the first step).
  void set_last_accelerations(const std::vector<Eigen::Vector3d>& accel_W_mps2);
  // Returns the recorded channels.
  const Channels& channels() const { return channels_; }

 private:
  const Articulation& articulation_;
  ChannelGroups groups_;
  Channels channels_;
  std::vector<int> segment_order_;  // link index of each segment, in body::all_segments() order
};

}  // namespace occsim::engine
