#include "scenes/assembly.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "body/hanavan_design.h"
#include "body/named_postures.h"
#include "body/thoracic_spine.h"
#include "body/whole_body.h"
#include "engine/contact.h"
#include "engine/erect_stance.h"
#include "engine/fluid_drag_field.h"
#include "engine/joint_angles.h"
#include "engine/joint_drive.h"
#include "engine/joint_slides.h"
#include "engine/link_drive.h"
#include "engine/passive_joints.h"
#include "engine/self_contact.h"
#include "engine/solid_support.h"
#include "engine/uniform_field.h"
#include "engine/walking_ground.h"
#include "restraints/airbag.h"
#include "restraints/belt.h"
#include "restraints/grip.h"
#include "restraints/impactor.h"
#include "scenes/belt_file.h"
#include "scenes/belt_landmarks.h"
#include "scenes/builtin_subjects.h"
#include "scenes/occupant_model.h"
#include "scenes/seating.h"
#include "scenes/tray.h"
#include "scenes/vehicle_file.h"

namespace occsim::scenes {

AnthropometryFile occupant_anthropometry(const OccupantSpec& o, const std::string& scene_file) {
  if (!o.anthropometry.empty()) return read_anthropometry_file(o.anthropometry_path);
  if (o.stature_m && o.mass_kg)
    return stature_mass_subject(*o.stature_m, *o.mass_kg, o.sex, o.stature_given_at,
                                o.mass_given_at, o.sex_given_at);
  std::optional<AnthropometryFile> subject = builtin_subject(o.subject);
  if (!subject) {
    std::string names;
    for (const std::string& n : builtin_subject_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError({{scene_file, 0, "occupant.subject",
                       "\"" + o.subject + "\" is not a built-in subject (allowed: " + names +
                           ", or occupant.anthropometry = \"file.toml\")"}});
  }
  return *subject;
}

std::array<Eigen::Vector3d, body::kJointCount> initial_joint_angles_rad(
    const body::BodyModel& model, const OccupantSpec& o) {
  const body::BodyPose pose = body::hanavan_pose(model, *body::named_posture(o.posture, model));
  std::array<Eigen::Vector3d, body::kJointCount> angles;
  // Orientation of each segment in B as the posture's chain builds it (the torso and head stay as
  // Hanavan has them), so that each joint's posture angles are relative to its parent in the
  // posture, whatever the scene sets; a model lists parents before children.
  std::array<Eigen::Matrix3d, body::kSegmentCount> R_BS;
  for (body::Segment s : body::all_segments())
    R_BS[body::index_of(s)] = pose[body::index_of(s)].R_BS;
  for (const body::JointModel& jm : model.joints) {
    const body::Joint j = jm.joint;
    const int i = body::index_of(j);
    const int parent = body::index_of(jm.parent);
    const int child = body::index_of(jm.child);
    // Hanavan's postures set only each limb's long axis (his limbs are solids of revolution, and
    // his transformation's turn about the axis is arbitrary): the joint takes the swing from its
    // zero pose to that axis, with no twist.
    const Eigen::Vector3d axis_P = R_BS[parent].transpose() * pose[child].R_BS.col(2);
    const Eigen::Matrix3d R_zero = engine::zero_rotation(j);
    const Eigen::Matrix3d R_PC =
        Eigen::Quaterniond::FromTwoVectors(R_zero.col(2), axis_P).toRotationMatrix() * R_zero;
    const Eigen::Vector3d posed = engine::anatomical_angles_rad(j, R_PC);
    angles[i] = o.joint_angles_rad[i] ? *o.joint_angles_rad[i] : posed;
    R_BS[child] = R_BS[parent] * engine::relative_rotation(j, posed);
  }
  return angles;
}

Eigen::Matrix3d orientation_from_roll_pitch_yaw(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

namespace {

// Returns the front face of the scene's surface with this name.
engine::ContactFace face_named(const Scene& scene, const std::string& name) {
  for (const SurfaceSpec& s : scene.surfaces)
    if (s.name == name) return front_face(surface_on_track(scene, s));
  throw std::logic_error("surface " + name + " checked by the parser is missing");
}

}  // namespace

std::vector<restraints::BeltSpec> belt_specs(const Scene& scene, const body::BodyModel& model,
                                             const engine::Articulation& articulation) {
  std::vector<restraints::BeltSpec> belts;
  bool chest_taken = false;
  for (const BeltFileSpec& b : scene.belts) {
    restraints::BeltSpec spec = b.spec;
    spec.points.push_back({-1, b.from_W_m, b.spec.retractor.enabled ? "retractor" : "anchor"});
    for (std::size_t j = 0; j < b.through.size(); ++j) {
      const BeltRoutePoint& p = b.through[j];
      restraints::BeltPoint point{-1,       p.point_m,         route_point_name(p, j),
                                  p.slides, p.friction_static, p.friction_dynamic};
      if (p.ring.empty() && p.landmark.empty()) {
        point.link = articulation.link_of(p.segment);
      } else if (p.ring.empty()) {
        const BeltLandmark l = *belt_landmark(model, p.landmark);
        point.link = articulation.link_of(l.segment);
        point.p_m = l.point_m;
        if (l.track_end_m && p.rides) {
          point.tracked = true;
          point.track_end_m = *l.track_end_m;
          point.track_friction = p.friction_dynamic;
          point.mark_m = l.mark_m;
          point.mark = l.mark;
          // A lap belt past the ASIS lies on the abdomen.
          point.abdomen = l.mark == "asis";
        }
        // The first belt point on the sternum carries the chest's deflection.
        point.chest = !chest_taken && p.landmark == "sternum";
        chest_taken = chest_taken || point.chest;
      }
      if (!p.ring.empty() && p.ring == b.buckle_pretensioner_ring)
        spec.buckle_pretensioner.point = spec.points.size();
      spec.points.push_back(point);
    }
    spec.points.push_back({-1, b.to_W_m, "anchor"});
    belts.push_back(std::move(spec));
  }
  return belts;
}

restraints::SoftTissueSpec tissue_in(restraints::SoftTissueSpec tissue,
                                     const body::BodyModel& model, body::Segment segment) {
  tissue.depth_m =
      2 * std::get<body::EllipticalCylinder>(model.segment(segment).solid).semi_axis_x_m;
  return tissue;
}

namespace {

// Seats the occupant (scenes/seating.h): moves the base onto the cushion (and against the back),
// then bends knees and ankles so that the feet rest; updates the angles and the pose.
void seat(const Scene& scene, Assembly& assembly,
          std::array<Eigen::Vector3d, body::kJointCount>& angles, const Eigen::Matrix3d& R_W_base) {
  Assembly* a = &assembly;
  const OccupantSpec& o = scene.occupant;
  if (o.placement != "free") {
    const engine::BodyState posed = engine::posed_state(a->articulation, a->pose);
    const engine::ContactFace cushion = face_named(scene, o.seat_cushion);
    a->pose.p_W_base_m +=
        o.placement == "seat"
            ? seat_placement_shift_m(a->model, a->articulation, posed, cushion,
                                     face_named(scene, o.seat_back), o.seat_gap_m)
            : cushion_placement_shift_m(a->model, a->articulation, posed, cushion, o.seat_gap_m);
  }
  FootRests rests;
  if (!o.heel_rest.empty()) rests.heel = face_named(scene, o.heel_rest);
  if (!o.foot_rest.empty()) rests.sole = face_named(scene, o.foot_rest);
  if (rests.heel || rests.sole) {
    angles = rest_feet(a->model, a->articulation, angles, R_W_base, a->pose.p_W_base_m,
                       scene.joints, rests);
    a->pose =
        engine::initial_pose_from_angles(a->articulation, angles, R_W_base, a->pose.p_W_base_m);
  }
}

}  // namespace

engine::WalkPlanSpec walk_plan_spec(const Scene& scene) {
  engine::WalkPlanSpec spec;
  spec.stride_s = scene.motion.gait.stride_s;
  spec.toe_off_fraction = scene.motion.gait.toe_off_fraction;
  for (const SurfaceSpec& s : scene.surfaces)
    if (s.name == scene.gait.floor) spec.floor_z_W_m = s.point_m.z();
  spec.duration_s = scene.sim.duration_s;
  spec.gravity_W_mps2 = scene.sim.gravity_mps2;
  return spec;
}

engine::Articulation occupant_articulation(const Scene& scene, const body::BodyModel& model) {
  return engine::with_sliding_joints(engine::full_body_articulation(model), scene.joints);
}

std::unique_ptr<Assembly> assemble(const Scene& scene, const SeatedStart* seated) {
  auto a = std::make_unique<Assembly>();
  a->model = occupant_model(scene.occupant, scene.file);
  a->articulation = occupant_articulation(scene, a->model);
  const Eigen::Matrix3d R_W_base = orientation_from_roll_pitch_yaw(scene.occupant.orientation_rad);
  OccupantSpec occupant = scene.occupant;
  // A waiter's tray: the right arm in the posture of least load sharing (scenes/tray.h).
  a->tray = scene_tray_posture(scene, a->model);
  if (const std::optional<body::TrayPosture>& tray = a->tray) {
    const body::Joint arm[] = {body::Joint::r_shoulder, body::Joint::r_elbow, body::Joint::r_wrist};
    for (int i = 0; i < 3; ++i)
      occupant.joint_angles_rad[body::index_of(arm[i])] =
          Eigen::Vector3d(tray->flexion_rad[i], 0, 0);
  }
  std::array<Eigen::Vector3d, body::kJointCount> angles =
      seated ? seated->joint_angles_rad : initial_joint_angles_rad(a->model, occupant);
  a->pose = engine::initial_pose_from_angles(
      a->articulation, angles, R_W_base, seated ? seated->p_W_base_m : scene.occupant.position_m);
  if (!seated) seat(scene, *a, angles, R_W_base);
  a->seated = {angles, a->pose.p_W_base_m};
  engine::Maneuver maneuver = scene.motion;
  // A walker sways over its stance foot (engine/walk_plan.h).
  if (maneuver.gait.stride_s > 0)
    maneuver.gait = engine::swaying_gait(maneuver.gait, a->model, a->articulation, angles, R_W_base,
                                         walk_plan_spec(scene));
  a->motion = engine::PrescribedMotion(maneuver, angles);
  std::optional<engine::WalkPlan> walk;
  if (scene.motion.gait.stride_s > 0) {
    // The walker's lower torso starts where the plan has it: its feet on the floor.
    walk = engine::plan_walk(a->model, a->articulation, a->motion, angles, R_W_base,
                             a->pose.p_W_base_m, walk_plan_spec(scene));
    a->pose.p_W_base_m = walk->samples.front().p_base_W_m;
  }
  a->world = std::make_unique<engine::World>(a->model, a->articulation, a->pose,
                                             scene.sim.time_step_s, scene.sim.colliders);
  a->pulse = engine::Pulse(scene.pulse.spec);
  const bool has_pulse = scene.pulse.spec.shape != engine::PulseShape::none;
  if (scene.sim.gravity_mps2 != Eigen::Vector3d::Zero() || has_pulse) {
    auto field = std::make_unique<engine::UniformField>(a->articulation, scene.sim.gravity_mps2,
                                                        has_pulse ? &a->pulse : nullptr);
    const engine::UniformField* f = field.get();
    a->settings.frame_accel_W_mps2 = [f](double t) { return f->frame_acceleration_W_mps2(t); };
    a->elements.push_back(std::move(field));
  }
  std::array<engine::JointResistance, body::kJointCount> joints = scene.joints;
  if (scene.occupant.neutral == "initial")
    for (body::Joint j : body::all_joints())
      for (int axis = 0; axis < 3; ++axis)
        joints[body::index_of(j)].axes[axis].neutral_rad = angles[body::index_of(j)][axis];
  if (std::any_of(a->articulation.links.begin(), a->articulation.links.end(),
                  [](const engine::Link& l) { return l.slides_at_all(); }))
    a->elements.push_back(std::make_unique<engine::JointSlides>(a->articulation, scene.joints));
  a->elements.push_back(std::make_unique<engine::PassiveJoints>(
      a->articulation, engine::with_stop_damping_caps(joints, a->model, scene.sim.time_step_s),
      a->motion));
  std::vector<engine::ContactSurface> surfaces;
  for (const SurfaceSpec& s : scene.surfaces)
    if (!walk || s.name != scene.gait.floor)  // a walker's floor reacts as the motion asks
      surfaces.push_back(contact_surface(surface_on_track(scene, s)));
  if (scene.occupant.self_contact)
    for (engine::ContactSurface& s : engine::self_contact_surfaces(a->model, a->articulation))
      surfaces.push_back(std::move(s));
  if (!surfaces.empty()) {
    a->elements.push_back(std::make_unique<engine::Contacts>(a->model, a->articulation, surfaces,
                                                             scene.sim.time_step_s, scene.columns));
  }
  if (!scene.belts.empty())
    a->elements.push_back(std::make_unique<restraints::Belts>(
        belt_specs(scene, a->model, a->articulation), has_pulse ? &a->pulse : nullptr,
        tissue_in(scene.chest, a->model, body::Segment::upper_torso),
        tissue_in(scene.abdomen, a->model, body::Segment::lower_torso)));
  if (!scene.grips.empty()) {
    std::vector<restraints::GripSpec> grips;
    const engine::BodyState posed = engine::posed_state(a->articulation, a->pose);
    for (auto [hand, g] : scene.grips) {
      g.link = a->articulation.link_of(hand);
      g.rim_W_m = posed.links[g.link].p_WScm_m;  // where the posed hand holds the rim
      grips.push_back(g);
    }
    a->elements.push_back(std::make_unique<restraints::Grips>(std::move(grips)));
  }
  if (!scene.airbags.empty())
    a->elements.push_back(
        std::make_unique<restraints::Airbags>(a->model, a->articulation, scene.airbags));
  if (scene.impactor.enabled) {
    const BeltLandmark target = *belt_landmark(a->model, scene.impactor.target);
    restraints::ImpactorSpec im;
    im.link = a->articulation.link_of(target.segment);
    im.p_S_m = target.point_m;
    im.axis_W = scene.impactor.axis_W;
    im.mass_kg = scene.impactor.mass_kg;
    im.speed_mps = scene.impactor.speed_mps;
    im.face_diameter_m = scene.impactor.face_diameter_m;
    im.time_step_s = scene.sim.time_step_s;
    im.tissue = tissue_in(scene.chest, a->model, target.segment);
    a->elements.push_back(std::make_unique<restraints::Impactor>(std::move(im)));
  }
  if (!scene.t1_motion.table.empty()) {
    // T1: the neck joint's centre on the upper torso (the top of Hanavan's rigid torso).
    const engine::Link& head = a->articulation.links.at(a->articulation.link_of(body::Joint::neck));
    engine::LinkDriveSpec drive;
    drive.link = head.parent;
    drive.point_S_m = head.pivot_in_parent_m;
    drive.path = scene.t1_motion.path;
    drive.name = "t1_drive";
    a->elements.push_back(std::make_unique<engine::LinkDrive>(a->articulation, drive));
  }
  if (scene.occupant.held_erect)
    a->elements.push_back(std::make_unique<engine::ErectStance>(a->model, a->articulation));
  if (walk)
    a->elements.push_back(std::make_unique<engine::WalkingGround>(
        a->articulation, *std::move(walk), a->model.mass_kg * scene.sim.gravity_mps2.norm()));
  a->elements.push_back(
      std::make_unique<engine::JointDrives>(a->articulation, a->motion, scene.sim.time_step_s));
  if (scene.drag.enabled)
    a->elements.push_back(std::make_unique<engine::FluidDragField>(
        a->model, a->articulation, scene.drag.fluid, scene.drag.segments));
  a->settings.duration_s = scene.sim.duration_s;
  a->settings.steps_per_sample =
      static_cast<int>(std::lround(1.0 / (scene.sim.sample_rate_hz * scene.sim.time_step_s)));
  a->settings.channels = scene.output;
  a->settings.sensors.gravity_W_mps2 = scene.sim.gravity_mps2;
  for (body::Segment thigh : {body::Segment::r_thigh, body::Segment::l_thigh})
    a->settings.sensors.femurs.push_back(engine::mid_shaft_cut(a->model, a->articulation, thigh));
  a->settings.sensors.t8_in_upper_torso_m = body::t8_in_upper_torso_m(a->model);
  a->settings.limits = scene.sim.limits;
  a->settings.steps_per_pose =
      static_cast<int>(std::lround(1.0 / (scene.render.fps * scene.sim.time_step_s)));
  a->settings.settle_max_s = scene.settle.max_s;
  a->settings.settle_energy_J = scene.settle.energy_J;
  return a;
}

}  // namespace occsim::scenes
