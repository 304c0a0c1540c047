// A scene: everything one run needs, validated and with every default filled in (the
// description, like Jolt's creation settings; assembly turns it into a world). Angles are in
// radians here; scene files write them in degrees. docs/scenes.md documents every key.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "body/model_kind.h"
#include "body/segment.h"
#include "engine/contact.h"
#include "engine/fluid_drag.h"
#include "engine/joint_resistance.h"
#include "engine/link_drive.h"
#include "engine/maneuver.h"
#include "engine/pulse.h"
#include "engine/recorder.h"
#include "engine/simulation.h"
#include "restraints/airbag.h"
#include "restraints/belt.h"
#include "restraints/grip.h"
#include "scenes/input_error.h"

namespace occsim::scenes {

struct OccupantSpec {
  body::ModelKind model = body::ModelKind::hanavan15;  // the segmentation (body/model_kind.h)
  // Built-in composite subject, used when anthropometry is empty: p5 ... p95 for hanavan15,
  // m5 ... f95 for huston17 (m50 unless the scene names one).
  std::string subject = "p50";
  std::string anthropometry;        // anthropometry file, as written in the scene
  std::string anthropometry_path;   // the same, resolved against the scene file's folder
  // A subject from stature and mass (body/stature_mass_subject.h) instead of subject or
  // anthropometry, with where each was given (for messages).
  std::optional<double> stature_m;
  std::optional<double> mass_kg;
  std::string sex = "male";
  Diagnostic stature_given_at, mass_given_at, sex_given_at;
  std::string posture = "guide_1";  // named posture (occsim postures)
  // A settled-state file (occsim settle) to start from instead of settling; as written in the
  // scene, resolved against its folder, and where it was given (for messages).
  std::string initial_state;
  std::string initial_state_path;
  Diagnostic initial_state_given_at;
  // Initial anatomical angles replacing the posture's, per joint (rad); unset joints keep it.
  std::array<std::optional<Eigen::Vector3d>, body::kJointCount> joint_angles_rad;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // lower torso centre of mass in W
  // "seat": x and z of position_m are replaced so that the body rests on the seat_cushion and
  // against the seat_back surfaces with a gap of seat_gap_m; "cushion": moved along the
  // cushion's normal onto it only; "free": position_m as given.
  std::string placement = "free";
  std::string seat_cushion = "seat_cushion";
  std::string seat_back = "seat_back";
  // The seat's place on its track (m, + forward): the seat_cushion and seat_back surfaces move
  // along x by this much (test procedures seat small occupants forward, large ones rearward).
  double seat_track_m = 0;
  double seat_gap_m = 0.005;
  // Surfaces the feet rest on after placement ("" = legs as posed): each knee's flexion is set so
  // that the heel rests on heel_rest, each ankle's so that the foot rests against foot_rest
  // (scenes/seating.h).
  std::string heel_rest;
  std::string foot_rest;
  // The body's contact with itself (engine/self_contact.h: the thighs against the abdomen).
  bool self_contact = true;
  // Huston's erect stance: the lower torso and feet held where the run starts (settling
  // included), the ground's reaction recorded as Huston's lift reports it (engine/erect_stance.h).
  bool held_erect = false;
  // A weight held in the hands (kg), half in each, as point masses at the hands' centres of mass
  // (the body model is built with it: scenes/occupant_model.h).
  double hand_load_kg = 0;
  // A waiter's tray on the right hand (kg, a point mass at its centre of mass), held level at eye
  // height in the posture of least load sharing (scenes/tray.h), with the shoulder's, elbow's
  // and wrist's maximal flexion moments (N m) that share it. Defaults: approximate mean adult
  // male maximal isometric moments (the ergonomics literature gives shoulder flexion 50-100,
  // elbow flexion 50-90 and wrist flexion 10-20 N m; not in the project's notes).
  double tray_kg = 0;
  std::array<double, 3> arm_strength_Nm = {70.0, 70.0, 15.0};
  // The occupant's seat in the vehicle, the second character of its ISO-MME channel codes:
  // "front_left" (1), "front_middle" (2), "front_right" (3), "rear_left" (4), "rear_middle"
  // (5), "rear_right" (6) or "undefined" (0).
  std::string seat_position = "undefined";
  // "anatomical": joint resistance is neutral in the standing posture (the file's neutral_deg);
  // "initial": every neutral angle is the initial posture's (a relaxed seated occupant).
  std::string neutral = "anatomical";
  // "mass": the default joint resistance, set for the p50, scaled to the body's mass
  // (engine::scaled_joint_resistance; Scene::joint_resistance_mass_ratio); "none": every body
  // takes it as set.
  std::string joint_scaling = "mass";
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
  // Where sim.duration_s is set, for problems found once the world is assembled (the memory the
  // outputs would take, app/output_memory.h).
  Diagnostic duration_given_at;
};

struct DragSpec {
  bool enabled = false;
  engine::FluidProperties fluid;
  std::array<bool, body::kSegmentCount> segments;  // immersed segments (default: all)
  DragSpec() { segments.fill(true); }
};

struct PulseFileSpec {
  engine::PulseSpec spec;  // table samples filled from `table` when given
  std::string table;       // CSV file as written in the scene ("" for an analytic shape)
  std::string table_path;  // resolved against the scene's folder
  std::string floor;       // the [[surface]] walked on: its plane, not its contact law
};

// [t1_motion]: T1 driven along a test's measured motion (engine/link_drive.h) from t = 0.
struct T1MotionFileSpec {
  std::string table;            // CSV time_s,x_mm,z_mm,rot_y_deg as written ("" for none)
  std::string table_path;       // resolved against the scene's folder
  engine::PrescribedPath path;  // in W (SAE): the data's z and rotation negated
};

// [impactor]: a pendulum impactor striking the thorax from t = 0 (restraints/impactor.h), through
// the scene's [chest] law.
struct ImpactorFileSpec {
  bool enabled = false;
  std::string target = "lower_sternum";  // an upper-torso landmark (scenes/belt_landmarks.h)
  Eigen::Vector3d axis_W = -Eigen::Vector3d::UnitX();  // the direction of travel, unit
  double mass_kg = 23.5;
  double speed_mps = 4.3;
  double face_diameter_m = 0.152;
};

// An interior surface as the scene file gives it (contact_surface() makes the engine's).
struct SurfaceSpec {
  std::string name;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  // a point of the plane, W
  Eigen::Vector3d normal{0, 0, -1};                   // out of the surface, as written
  double tilt_deg = 0;                                // then turned about y by this angle
  std::optional<Eigen::Vector3d> u;                   // in-plane axis of the rectangle
  Eigen::Vector2d size_m{0, 0};                       // rectangle; 0 0 = unbounded plane
  double depth_m = 0;  // > 0: a closed box extending this far behind the rectangle; 0: a panel
  bool drawn = true;   // drawn in frames (false when a mesh shows it)
  engine::ContactCharacteristic characteristic;
  int column = -1;  // index into Scene::columns of the collapsing column it sits on, or -1
};

// [gait]: the hips, knees and ankles walk through a stride's table (scenes/gait_file.h); the
// walker's lower torso follows the path its feet set and the floor's reaction follows from the
// motion (engine/walking_ground.h).
struct GaitFileSpec {
  std::string table;            // CSV file as written in the scene ("" for no gait)
  std::string table_path;       // resolved against the scene's folder
  std::string floor = "floor";  // the [[surface]] walked on: its plane, not its contact law
  double toe_off_percent = 60;  // as written (motion.gait has it as a fraction)
};

struct SettleSpec {
  double max_s = 0;        // settling time allowed before t = 0 (0: no settling)
  double energy_J = 0.05;  // settled when the kinetic energy falls below this
};

// A point a belt runs through: a ring fixed in the vehicle (D-ring, buckle tongue), or a body
// point, a named landmark on a segment's solid or a point in its frame.
struct BeltRoutePoint {
  std::string ring;  // the ring's name, point_m in W; "" for a body point
  body::Segment segment{};
  std::string landmark;  // "right_shoulder", ..., or "" when point_m is used
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
  bool slides = true;  // the webbing slides through it with friction (else it is tied there)
  bool rides = true;   // at a landmark with a track: it may ride across the body along it
  double friction_static = 0;
  double friction_dynamic = 0;
};

struct BeltFileSpec {
  std::string name;
  Eigen::Vector3d from_W_m = Eigen::Vector3d::Zero();  // first end (the retractor, if any)
  Eigen::Vector3d to_W_m = Eigen::Vector3d::Zero();    // last end (an anchor)
  std::vector<BeltRoutePoint> through;                 // rings and body points in order
  std::string buckle_pretensioner_ring;                // the ring the buckle pretensioner draws
  // Webbing, slack, retractor, pretensioner, load limiter, span names (points: assembly.h).
  restraints::BeltSpec spec;
};

// A mesh asset drawn with the run (visual only: physics stays on the surfaces and solids).
struct MeshSpec {
  std::string file;       // as written in the scene
  std::string file_path;  // resolved against the scene's folder
  // Where `file` was given (problem left empty), for problems found once the file is read.
  Diagnostic file_given_at;
  // "vehicle" (W; a surface's name means the same, surfaces being fixed in the vehicle) or a
  // segment name: the frame the mesh rides in.
  std::string on = "vehicle";
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();    // in that frame
  Eigen::Vector3d rotation_rad = Eigen::Vector3d::Zero();  // roll, pitch, yaw: Rz Ry Rx
  double scale = 1;                                        // file units to metres
  Eigen::Vector3d colour{0.55, 0.56, 0.6};
  std::vector<std::string> hidden_from;  // camera presets that do not draw it (it would block)
};

// How a run is drawn (render/, app/run_painter).
// The camera presets a scene's render.camera, occsim render --camera and a mesh's hidden_from
// may name (app/run_painter.cpp places each).
inline constexpr std::array<std::string_view, 8> kCameraPresets = {
    "side", "front", "top", "iso", "follow", "follow_side", "follow_top", "custom"};

struct RenderSpec {
  bool enabled = true;
  double fps = 1000;  // frames per simulated second (1000: slow motion, one per millisecond)
  int width = 1280;
  int height = 720;
  std::string camera = "side";                        // side, front, top, iso, follow, custom
  Eigen::Vector3d camera_position_m{0.3, 3.0, -0.6};  // custom camera, W
  Eigen::Vector3d camera_target_m{0.3, 0.0, -0.3};
  double fov_deg = 35;
};

struct Scene {
  std::string file;  // where it was read from
  std::string name;  // scene.name, or the file's stem
  std::string description;
  OccupantSpec occupant;
  SimSpec sim;
  // Each joint's passive resistance: the defaults (scaled to the occupant's body unless
  // occupant.joint_scaling = "none"), with the scene's own [joints] values as given.
  std::array<engine::JointResistance, body::kJointCount> joints;
  // The scale of the defaults (engine::scaled_joint_resistance): the occupant's mass over the
  // p50's, for whom they were set (default_joint_resistance_mass_kg); 1 with joint_scaling =
  // "none".
  double joint_resistance_mass_ratio = 1;
  engine::Maneuver motion;
  DragSpec drag;
  PulseFileSpec pulse;
  T1MotionFileSpec t1_motion;
  GaitFileSpec gait;  // its stride's table in motion.gait
  SettleSpec settle;
  std::vector<engine::CollapsingColumn> columns;  // [[column]]: steering columns
  // [[grip]]: hands holding the wheel where they were posed (link and rim point set by assembly)
  std::vector<std::pair<body::Segment, restraints::GripSpec>> grips;
  std::vector<SurfaceSpec> surfaces;
  std::vector<BeltFileSpec> belts;
  std::vector<restraints::AirbagSpec> airbags;  // [[airbag]] (scenes/airbag_file.h)
  ImpactorFileSpec impactor;
  // [chest]: the thorax under the belts' sternum point; [abdomen]: under a lap belt above the
  // ASIS (depths from the body).
  restraints::SoftTissueSpec chest = restraints::chest_tissue();
  restraints::SoftTissueSpec abdomen = restraints::abdomen_tissue();
  std::vector<MeshSpec> meshes;
  RenderSpec render;
  engine::ChannelGroups output;
  bool isomme = false;  // output.isomme: also write the run as an ISO-MME data set (DIR/isomme)
  // output.channels_format: "csv" (channels.csv) or "npz" (channels.npz, NumPy's archive of
  // arrays: app/channels_npz.h)
  std::string channels_format = "csv";
  // output.channels_csv_precision: "float32" (each channel of channels.csv but time_s as the
  // shortest text that reads back as the same 32-bit float) or "float64" (as the same double);
  // app/channels_csv.h.
  std::string channels_csv_precision = "float32";
};

}  // namespace occsim::scenes
