// A scene: everything one run needs, validated and with every default filled in (the
// description, like Jolt's creation settings; assembly turns it into a world). Angles are in
// radians here; scene files write them in degrees. docs/scenes.md documents every key.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "body/segment.h"
#include "engine/fluid_drag.h"
#include "engine/joint_resistance.h"
#include "engine/maneuver.h"
#include "engine/recorder.h"
#include "engine/simulation.h"

namespace occsim::scenes {

struct OccupantSpec {
  std::string subject = "p50";      // built-in composite subject, used when anthropometry is empty
  std::string anthropometry;        // anthropometry file, as written in the scene
  std::string anthropometry_path;   // the same, resolved against the scene file's folder
  std::string posture = "guide_1";  // named posture (occsim postures)
  // Initial anatomical angles replacing the posture's, per joint (rad); unset joints keep it.
  std::array<std::optional<Eigen::Vector3d>, body::kJointCount> joint_angles_rad;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // lower torso centre of mass in W
  // Orientation of the body frame B in W: R = Rz(yaw) Ry(pitch) Rx(roll), (roll, pitch, yaw).
  Eigen::Vector3d orientation_rad = Eigen::Vector3d::Zero();
};

struct SimSpec {
  Eigen::Vector3d gravity_mps2{0, 0, 9.80665};  // W frame (z down: standard gravity)
  double time_step_s = 1e-4;
  double duration_s = 1.0;
  double sample_rate_hz = 1000;
  bool colliders = true;  // one Bullet collider per segment
  engine::RunawayLimits limits;
};

struct DragSpec {
  bool enabled = false;
  engine::FluidProperties fluid;
  std::array<bool, body::kSegmentCount> segments;  // immersed segments (default: all)
  DragSpec() { segments.fill(true); }
};

struct Scene {
  std::string file;  // where it was read from
  std::string name;  // scene.name, or the file's stem
  std::string description;
  OccupantSpec occupant;
  SimSpec sim;
  std::array<engine::JointResistance, body::kJointCount> joints;
  engine::Maneuver motion;
  DragSpec drag;
  engine::ChannelGroups output;
};

}  // namespace occsim::scenes
