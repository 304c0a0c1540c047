// Assembly of a run from a scene: the occupant's body model, the articulated body in its
// initial pose, the prescribed motion and the force elements.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "body/body_model.h"
#include "body/tray_posture.h"
#include "engine/articulation.h"
#include "engine/force_element.h"
#include "engine/maneuver.h"
#include "engine/simulation.h"
#include "engine/walk_plan.h"
#include "engine/world.h"
#include "restraints/belt.h"
#include "scenes/anthropometry_file.h"
#include "scenes/scene.h"
#include "scenes/seated_start.h"

namespace occsim::scenes {

// Returns the occupant's anthropometry: the file if the scene names one, else the built-in
// subject. Throws InputError (naming `scene_file`) for an unknown subject or a bad file.
AnthropometryFile occupant_anthropometry(const OccupantSpec& o, const std::string& scene_file);

// Returns the initial anatomical angles of every joint (rad): the named posture's (each limb's
// long axis as Hanavan places it, reached from the joint's zero by a swing without twist),
// replaced where the scene sets occupant.joint_angles_deg; the joints it does not set keep the
// posture's angles, relative to their parents (a hand stays in line with its forearm however the
// elbow is set). The posture must exist.
std::array<Eigen::Vector3d, body::kJointCount> initial_joint_angles_rad(
    const body::BodyModel& model, const OccupantSpec& o);

// Returns a walking scene's plan settings (engine/walk_plan.h): its gait's stride and toe-off,
// its [gait] floor's height (W z, m), the run's length and gravity.
engine::WalkPlanSpec walk_plan_spec(const Scene& scene);

// Returns the orientation of B in W for (roll, pitch, yaw) in rad: Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d orientation_from_roll_pitch_yaw(const Eigen::Vector3d& roll_pitch_yaw_rad);

// Returns the model's whole-body articulation as the scene's run has it: its joints sliding where
// the scene's joint resistance gives them a slide stiffness (engine/joint_slides.h).
engine::Articulation occupant_articulation(const Scene& scene, const body::BodyModel& model);

// Everything a run of a scene needs, built from a valid scene.
struct Assembly {
  body::BodyModel model;
  engine::Pulse pulse;  // the vehicle's (no pulse: W is inertial)
  engine::Articulation articulation;
  engine::InitialPose pose;
  engine::PrescribedMotion motion;
  std::unique_ptr<engine::World> world;
  std::vector<std::unique_ptr<engine::ForceElement>> elements;
  engine::SimulationSettings settings;
  SeatedStart seated;  // the initial angles and base position the pose was built from
  std::optional<body::TrayPosture> tray;  // a waiter's tray: the arm's posture (scenes/tray.h)
};

// Returns the belts of a scene for a body model and articulation: ends and rings in W, body
// points (landmarks resolved) in segment frames; the first point at the sternum landmark over all
// belts is the chest point.
std::vector<restraints::BeltSpec> belt_specs(const Scene& scene, const body::BodyModel& model,
                                             const engine::Articulation& articulation);

// Returns the tissue law with the depth (m) of the model's segment (an elliptical cylinder: the
// chest in the upper torso, the abdomen in the lower).
restraints::SoftTissueSpec tissue_in(restraints::SoftTissueSpec tissue,
                                     const body::BodyModel& model, body::Segment segment);

// Returns the assembled run of a valid scene (see parse_scene); with `seated` (from a settled
// state of the same settle key), the occupant starts from it instead of being seated again.
std::unique_ptr<Assembly> assemble(const Scene& scene, const SeatedStart* seated = nullptr);

}  // namespace occsim::scenes
