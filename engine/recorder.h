// Samples a run into channels: per segment displacement from the first sample (in the vehicle
// frame: the excursion), orientation, velocity, angular velocity and acceleration (W frame); per
// joint anatomical angles and applied torques; whole-body centre of mass, linear and angular
// momentum about it and kinetic energy; the force elements' own channels; the crash group.
#pragma once

#include <functional>
#include <memory>
#include <optional>

#include "channels/channels.h"
#include "engine/articulation.h"
#include "engine/body_state.h"
#include "engine/force_element.h"
#include "engine/section_load.h"
#include "engine/whole_body_motion.h"

namespace occsim::engine {

// Which groups of channels a run records.
struct ChannelGroups {
  bool segments = true;
  bool joints = true;
  bool whole_body = true;
  // Vehicle pulse, unfiltered accelerometers (head, upper torso, lower torso, T8), section loads
  // (upper neck, lumbar, mid-femur) and landmark excursions (knees, T1, H-point) for the crash
  // criteria.
  bool crash = false;
};

// What the crash group's sensors need to know of the body and the field: where the femurs' load
// cells cut the thighs (right, left), where the mid-spine accelerometer sits on the upper torso
// (body/thoracic_spine.h; none: no T8 channels), and gravity (the field acceleration is gravity
// minus the frame's acceleration).
struct CrashSensors {
  std::vector<MidShaftCut> femurs;
  std::optional<Eigen::Vector3d> t8_in_upper_torso_m;
  Eigen::Vector3d gravity_W_mps2 = Eigen::Vector3d::Zero();
};

// What one integration step did: the state it started from, the loads applied during it and
// the accelerations they produced (per link, W).
struct StepRecord {
  const BodyState& before;
  const Loads& loads;
  const std::vector<Eigen::Vector3d>& accel_W_mps2;
  const std::vector<Eigen::Vector3d>& alpha_W_rad_s2;
};

class Recorder {
 public:
  // Prepares the channels of an articulation for the chosen groups, the elements' channels, and
  // (for accelerometers) the acceleration of W in inertial space as a function of time.
  Recorder(const Articulation& a, ChannelGroups groups,
           const std::vector<std::unique_ptr<ForceElement>>& elements,
           std::function<Eigen::Vector3d(double)> frame_accel_W_mps2, CrashSensors sensors);
  // Reserves room for this many samples (and for the columns post-processing appends).
  void reserve(std::size_t samples);
  // Appends one sample of state s, reached by the step `step`; `whole_body` is s's whole-body
  // motion if the caller has it (null: computed here when the whole-body group is recorded).
  void sample(const BodyState& s, const StepRecord& step,
              const WholeBodyMotion* whole_body = nullptr);
  // Returns the recorded channels.
  const Channels& channels() const { return channels_; }
  // Returns the recorded channels, moved out: the recorder is done.
  Channels take_channels() { return std::move(channels_); }

 private:
  const Articulation& articulation_;
  ChannelGroups groups_;
  const std::vector<std::unique_ptr<ForceElement>>& elements_;
  std::function<Eigen::Vector3d(double)> frame_accel_W_mps2_;
  CrashSensors sensors_;
  Channels channels_;
  std::vector<int> segment_order_;  // link index of each segment, in body::all_segments() order
  std::vector<Eigen::Matrix3d> anatomical_axes_;  // per link: P of its joint (joint_angles.h)
  std::vector<Eigen::Vector3d> p_start_W_m_;      // per link, at the first sample
  std::vector<SectionLoad> joint_loads_;          // scratch: per link, the sample's joint loads
  // An accelerometer fixed at a point of a link (in its segment frame, from the centre of mass).
  struct Accelerometer {
    int link = -1;
    Eigen::Vector3d p_S_m = Eigen::Vector3d::Zero();
  };
  std::vector<Accelerometer> accelerometers_;     // head, upper torso, lower torso, T8
  std::vector<int> section_links_;                // children of the neck and lumbar joints
  // Landmarks whose excursion is recorded: each the mean of some links' joint centres.
  struct Landmark {
    std::vector<int> joint_links;
    Eigen::Vector3d start_W_m;
  };
  std::vector<Landmark> landmarks_;

  // Returns the landmark's position in W.
  Eigen::Vector3d landmark_W(const BodyState& s, const Landmark& l) const;
};

}  // namespace occsim::engine
