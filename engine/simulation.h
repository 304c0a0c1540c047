// One run: step a world with its force elements for a duration, sample channels, watch for
// instability and gather the whole-body statistics of the summary.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "channels/channels.h"
#include "engine/force_element.h"
#include "engine/recorder.h"
#include "engine/settled_state.h"
#include "engine/world.h"

namespace occsim::engine {

// A run is stopped as unstable when a value is not finite or a segment moves faster than this.
struct RunawayLimits {
  double max_speed_mps = 100;            // centre-of-mass speed of any segment in W
  double max_angular_speed_rad_s = 500;  // angular speed of any segment in W
};

struct SimulationSettings {
  double duration_s = 1;
  int steps_per_sample = 10;
  ChannelGroups channels;
  RunawayLimits limits;
  // Before t = 0 the body may settle (under the elements, which see negative times: no pulse,
  // no belts yet) for up to settle_max_s, until its kinetic energy falls below settle_energy_J.
  double settle_max_s = 0;
  double settle_energy_J = 0.05;
  // If given, the run starts from this settled state instead of settling (it must come from the
  // same scene's settling: see SettledState).
  const SettledState* start_from = nullptr;
  // Poses for drawing the run are kept every steps_per_pose steps from t = 0 (0: none).
  int steps_per_pose = 0;
  // Acceleration of W in inertial space at time t (the vehicle's), for accelerometer channels.
  std::function<Eigen::Vector3d(double)> frame_accel_W_mps2 = [](double) {
    return Eigen::Vector3d::Zero().eval();
  };
  // The crash group's femur load cells and gravity (see CrashSensors).
  CrashSensors sensors;
  // Polled every millisecond of simulated time; returning true ends the run early with
  // RunResult::stopped set (the caller was asked to stop, e.g. by SIGINT).
  std::function<bool()> stop_requested = [] { return false; };
  // If given, called after every sample with the row just recorded (`columns` values, valid
  // during the call): a caller can use the rows while the run goes on (app/channels_csv_stream.h).
  std::function<void(const double* row, std::size_t columns)> sampled;
};

// Extremes and end points gathered every step, for summary.json.
struct RunStatistics {
  long steps = 0;         // after settling
  long settle_steps = 0;  // before t = 0
  double settle_end_kinetic_energy_J = 0;
  double max_angular_momentum_Nms = 0;          // max over time of |L| about the centre of mass
  double max_segment_angular_momentum_Nms = 0;  // max over time of sum |L_i|
  double max_linear_momentum_Ns = 0;
  double max_com_displacement_m = 0;
  Eigen::Vector3d p_WCm_start_m;
  Eigen::Matrix3d R_W_base_start, R_W_base_end;
  std::vector<double> sample_time_s;               // at every sample
  std::vector<Eigen::Vector3d> p_W_base_sample_m;  // base centre of mass at every sample
};

// The pose of every link at one instant (link order), enough to draw the body, and the points
// the force elements are drawn through (ForceElement::drawn_points_W, in element order).
struct PoseFrame {
  double time_s = 0;
  std::vector<Eigen::Vector3d> p_WScm_m;
  std::vector<Eigen::Quaterniond> q_WS;
  std::vector<Eigen::Vector3d> drawn_points_W{};
};

struct RunResult {
  bool complete = true;  // ran for the whole duration
  bool stopped = false;  // ended early (not complete) because settings.stop_requested() said so
  std::string failure;   // for an unstable run: segment, quantity, value, limit and time
  Channels channels;
  RunStatistics statistics;
  BodyState start_state;         // at t = 0, after settling
  std::vector<PoseFrame> poses;  // every steps_per_pose steps
  // The state at t = 0: the one settling reached (when it ran to its end, not stopped), or the
  // one the run started from.
  std::optional<SettledState> settled;
};

// Returns the pose frame of a state, with the elements' drawn points.
PoseFrame pose_of(const BodyState& s,
                  const std::vector<std::unique_ptr<ForceElement>>& elements = {});

// Runs the world with the elements for settings.duration_s, after settling (or from
// settings.start_from). Throws std::invalid_argument if start_from does not fit the world.
RunResult simulate(World& world, std::vector<std::unique_ptr<ForceElement>>& elements,
                   const SimulationSettings& settings);

}  // namespace occsim::engine
