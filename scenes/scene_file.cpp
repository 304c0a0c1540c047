#include "scenes/scene_file.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <tuple>

#include "body/hanavan_design.h"
#include "body/named_postures.h"
#include "body/stature_mass_subject.h"
#include "engine/joint_angles.h"
#include "engine/joint_axis_inertia.h"
#include "io/input_file.h"
#include "scenes/airbag_file.h"
#include "scenes/assembly.h"
#include "scenes/belt_file.h"
#include "scenes/embedded_assets.h"
#include "scenes/gait_file.h"
#include "scenes/occupant_model.h"
#include "scenes/scene_overrides.h"
#include "scenes/text_file.h"
#include "scenes/toml_reader.h"
#include "scenes/vehicle_file.h"

namespace occsim::scenes {
namespace {

constexpr double kRadPerDeg = M_PI / 180.0;
constexpr const char* kResistanceAsset = "joints/resistance.toml";
constexpr const char* kHustonSpineAsset = "joints/huston17_spine.toml";

// Ranges of the scene schema: physically meaningful bounds, wide enough for any study.
const Range kAngleDeg{-360, 360, "deg"};
const Range kLimitDeg{-180, 180, "deg"};
const Range kPositionM{-1e3, 1e3, "m"};
const Range kGravity{-1e3, 1e3, "m/s^2"};
const Range kTimeStep{1e-6, 1e-2, "s"};
const Range kDuration{1e-6, 3600, "s"};
const Range kSampleRate{1, 1e6, "Hz"};
const Range kSpeedLimit{1, 1e4, "m/s"};
const Range kSpinLimit{1, 1e5, "rad/s"};
const Range kStiffness{0, 1e6, "N m/rad"};
const Range kStopMoment{0, 1e5, "N m"};
const Range kStopGrowth{0.1, 90, "deg"};
const Range kStopDampingTime{0, 1, "s"};
const Range kDamping{0, 1e4, "N m s/rad"};
const Range kFriction{0, 1e4, "N m"};
const Range kSlideStiffness{0, 1e8, "N/m"};
const Range kSlideDamping{0, 1e5, "N s/m"};
const Range kPhaseTime{0, 3600, "s"};
const Range kRepeat{1, 10000, "cycles"};
const Range kDensity{0.1, 5000, "kg/m^3"};
const Range kDragCoefficient{0, 10, "(dimensionless)"};

// The crash channels' lowest sample rate (SAE J211: 10 kHz for CFC 1000).
constexpr double kCrashSampleRateHz = 10000;

using engine::kDampingStabilityLimit;  // engine/joint_axis_inertia.h
using engine::kStiffnessStabilityLimit;

std::string segment_list(body::ModelKind model) {
  std::string list;
  for (body::Segment x : body::segments_of(model))
    list += (list.empty() ? "" : ", ") + std::string(body::name_of(x));
  return list;
}

// Returns the joint of this name if the model has it.
std::optional<body::Joint> model_joint(body::ModelKind model, std::string_view name) {
  const std::optional<body::Joint> j = body::joint_named(name);
  const std::vector<body::Joint>& has = body::joints_of(model);
  if (j && std::find(has.begin(), has.end(), *j) != has.end()) return j;
  return std::nullopt;
}

// Returns the segment of this name if the model has it.
std::optional<body::Segment> model_segment(body::ModelKind model, std::string_view name) {
  const std::optional<body::Segment> s = body::segment_named(name);
  const std::vector<body::Segment>& has = body::segments_of(model);
  if (s && std::find(has.begin(), has.end(), *s) != has.end()) return s;
  return std::nullopt;
}

class SceneReader {
 public:
  explicit SceneReader(std::string file, body::ModelKind model = body::ModelKind::hanavan15)
      : file_(file), in_(std::move(file)), model_(model) {}

  // Reads the [joints] table over `joints` (every joint name optional, every key optional).
  void joints(const toml::table& t, std::array<engine::JointResistance, body::kJointCount>& out) {
    for (const auto& [key, node] : t) {
      const std::optional<body::Joint> j = model_joint(model_, key.str());
      if (!j) {
        in_.error(&node, dotted("joints", key.str()),
                  "unknown joint (allowed: " + body::joint_names_of(model_) + ")");
        continue;
      }
      joint(in_.table(t, "joints", key.str()), dotted("joints", key.str()),
            out[body::index_of(*j)]);
    }
  }

  Scene scene(const toml::table& root) {
    Scene s;
    s.file = file_;
    in_.check_keys(root, "",
                   {"scene",     "occupant", "sim",    "joints",  "motion", "drag",    "pulse",
                    "t1_motion", "gait",     "settle", "column",  "grip",   "surface", "belt",
                    "airbag",    "impactor", "chest",  "abdomen", "mesh",   "render",  "output"});
    const toml::table& meta = in_.table(root, "", "scene");
    in_.check_keys(meta, "scene", {"name", "description", "base", "extend"});
    s.name = in_.text(meta, "scene", "name", std::filesystem::path(file_).stem().string());
    s.description = in_.text(meta, "scene", "description", "");
    occupant(in_.table(root, "", "occupant"), s.occupant);
    model_ = s.occupant.model;
    s.joints = default_joint_resistance(model_);
    sim(in_.table(root, "", "sim"), s.sim);
    joints(in_.table(root, "", "joints"), s.joints);
    motion(in_.table(root, "", "motion"), s.motion);
    drag(in_.table(root, "", "drag"), s.drag);
    read_pulse(in_, in_.table(root, "", "pulse"), file_, s.pulse);
    read_t1_motion(in_, in_.table(root, "", "t1_motion"), file_, s.t1_motion);
    read_gait(in_, in_.table(root, "", "gait"), file_, s.gait, s.motion.gait);
    read_settle(in_, in_.table(root, "", "settle"), s.settle);
    read_columns(in_, root.get("column"), s);
    read_grips(in_, root.get("grip"), s);
    read_surfaces(in_, root.get("surface"), s);
    read_belts(in_, root.get("belt"), s.belts);
    read_airbags(in_, root.get("airbag"), s.airbags);
    read_impactor(in_, in_.table(root, "", "impactor"), s.impactor);
    read_tissue(in_, in_.table(root, "", "chest"), "chest", s.chest);
    read_tissue(in_, in_.table(root, "", "abdomen"), "abdomen", s.abdomen);
    read_meshes(in_, root.get("mesh"), file_, s.surfaces, s.meshes);
    render(in_.table(root, "", "render"), s.sim, s.render);
    output(in_.table(root, "", "output"), s.sim, s.output, s.isomme, s.channels_format,
           s.channels_csv_precision);
    in_.throw_if_any();
    check_with_body(root, s);
    in_.throw_if_any();
    return s;
  }

  TomlReader& reader() { return in_; }

 private:
  void joint(const toml::table& t, const std::string& k, engine::JointResistance& r) {
    in_.check_keys(
        t, k,
        {"damping_Nms_per_rad", "friction_Nm", "stop_max_moment_Nm", "stop_damping_time_s",
         "slide_stiffness_N_per_m", "slide_damping_Ns_per_m", "flexion", "abduction", "twist"});
    r.damping_Nms_per_rad =
        in_.number(t, k, "damping_Nms_per_rad", r.damping_Nms_per_rad, kDamping);
    r.friction_Nm = in_.number(t, k, "friction_Nm", r.friction_Nm, kFriction);
    r.stop_max_moment_Nm =
        in_.number(t, k, "stop_max_moment_Nm", r.stop_max_moment_Nm, kStopMoment);
    r.stop_damping_time_s =
        in_.number(t, k, "stop_damping_time_s", r.stop_damping_time_s, kStopDampingTime);
    // The joint centre's slide along the parent segment's x, y, z: [x, y, z].
    for (const auto& [key, out, range] :
         {std::tuple{"slide_stiffness_N_per_m", &r.slide_stiffness_N_per_m, kSlideStiffness},
          {"slide_damping_Ns_per_m", &r.slide_damping_Ns_per_m, kSlideDamping}}) {
      const std::vector<double> v = in_.numbers(t, k, key, {out->x(), out->y(), out->z()}, range);
      if (v.size() == 3)
        *out = {v[0], v[1], v[2]};
      else
        in_.error(t.get(key), dotted(k, key),
                  "is not [x, y, z] (allowed: three numbers, along the parent segment's axes)");
    }
    for (int axis = 0; axis < 3; ++axis) {
      const char* name = engine::anatomical_axis_name(axis);
      const toml::table& a = in_.table(t, k, name);
      const std::string ak = dotted(k, name);
      engine::AxisResistance& ax = r.axes[axis];
      in_.check_keys(a, ak,
                     {"min_deg", "max_deg", "neutral_deg", "stiffness_Nm_per_rad", "stop_Nm",
                      "stop_growth_deg", "min_shift", "max_shift"});
      ax.min_rad = kRadPerDeg * in_.number(a, ak, "min_deg", ax.min_rad / kRadPerDeg, kLimitDeg);
      ax.max_rad = kRadPerDeg * in_.number(a, ak, "max_deg", ax.max_rad / kRadPerDeg, kLimitDeg);
      ax.neutral_rad =
          kRadPerDeg * in_.number(a, ak, "neutral_deg", ax.neutral_rad / kRadPerDeg, kLimitDeg);
      ax.stiffness_Nm_per_rad =
          in_.number(a, ak, "stiffness_Nm_per_rad", ax.stiffness_Nm_per_rad, kStiffness);
      if (ax.min_rad > ax.max_rad)
        in_.error(a.get("max_deg") ? a.get("max_deg") : a.get("min_deg"), dotted(ak, "max_deg"),
                  "the range of motion is empty: max_deg " + number_text(ax.max_rad / kRadPerDeg) +
                      " < min_deg " + number_text(ax.min_rad / kRadPerDeg) +
                      " (allowed: min_deg <= max_deg)");
      // Both ends of the range: [at min_deg, at max_deg].
      const std::vector<double> moment =
          in_.numbers(a, ak, "stop_Nm", {ax.stop[0].moment_Nm, ax.stop[1].moment_Nm}, kStopMoment);
      const std::vector<double> growth = in_.numbers(
          a, ak, "stop_growth_deg",
          {ax.stop[0].growth_rad / kRadPerDeg, ax.stop[1].growth_rad / kRadPerDeg}, kStopGrowth);
      for (const auto& [key, values] :
           {std::pair{"stop_Nm", &moment}, {"stop_growth_deg", &growth}})
        if (values->size() != 2)
          in_.error(a.get(key), dotted(ak, key),
                    "is not [at min_deg, at max_deg] (allowed: two numbers)");
      if (moment.size() == 2 && growth.size() == 2)
        for (int end = 0; end < 2; ++end) ax.stop[end] = {moment[end], kRadPerDeg * growth[end]};
      for (int end = 0; end < 2; ++end) limit_shift(a, ak, axis, end, ax);
    }
  }

  // [axis].min_shift or max_shift: how that end of the range moves with another axis's angle.
  void limit_shift(const toml::table& a, const std::string& ak, int axis, int end,
                   engine::AxisResistance& ax) {
    const char* key = end == 0 ? "min_shift" : "max_shift";
    const std::string sk = dotted(ak, key);
    engine::LimitShift& s = ax.shift[end];
    const toml::node* given = a.get(key);
    if (given) {
      const toml::table& t = in_.table(a, ak, key);
      in_.check_keys(t, sk, {"axis", "from_deg", "to_deg", "by_deg"});
      const std::string fallback = s.axis < 0 ? "none" : engine::anatomical_axis_name(s.axis);
      const std::string other =
          in_.choice(t, sk, "axis", fallback, {"none", "flexion", "abduction", "twist"});
      s.axis = -1;
      for (int i = 0; i < 3; ++i)
        if (other == engine::anatomical_axis_name(i)) s.axis = i;
      if (s.axis == axis)
        in_.error(t.get("axis"), dotted(sk, "axis"),
                  "is the axis whose limit it moves (allowed: another axis, or none)");
      s.from_rad = kRadPerDeg * in_.number(t, sk, "from_deg", s.from_rad / kRadPerDeg, kLimitDeg);
      s.to_rad = kRadPerDeg * in_.number(t, sk, "to_deg", s.to_rad / kRadPerDeg, kLimitDeg);
      s.shift_rad = kRadPerDeg * in_.number(t, sk, "by_deg", s.shift_rad / kRadPerDeg, kLimitDeg);
      if (s.axis >= 0 && !(s.from_rad < s.to_rad))
        in_.error(t.get("to_deg"), dotted(sk, "to_deg"),
                  "is not above from_deg " + number_text(s.from_rad / kRadPerDeg) +
                      " (allowed: from_deg < to_deg, deg)");
    }
    // The moved limit may not cross the other end of the range (a shift kept from the defaults
    // is checked against the limits this scene sets).
    const double moved = (end == 0 ? ax.min_rad : ax.max_rad) + s.shift_rad;
    if (s.axis >= 0 && (end == 0 ? moved > ax.max_rad : moved < ax.min_rad))
      in_.error(given ? given : a.get(end == 0 ? "min_deg" : "max_deg"), dotted(sk, "by_deg"),
                "moves the limit to " + number_text(moved / kRadPerDeg) +
                    " deg, across the range's other end (allowed: min_deg <= max_deg throughout)");
  }

  // occupant.stature_m and mass_kg (both or neither, not with an anthropometry file), sex.
  void stature_and_mass(const toml::table& t, OccupantSpec& o) {
    const std::string k = "occupant";
    if (t.contains("stature_m"))
      o.stature_m = in_.number(t, k, "stature_m", 0, {body::kMinStature_m, body::kMaxStature_m, "m"});
    if (t.contains("mass_kg")) o.mass_kg = in_.number(t, k, "mass_kg", 0, {0, 500, "kg"});
    o.sex = in_.choice(t, k, "sex", o.sex, {"male", "female"});
    o.stature_given_at = in_.locate(t.get("stature_m"), "occupant.stature_m", "");
    o.mass_given_at = in_.locate(t.get("mass_kg"), "occupant.mass_kg", "");
    o.sex_given_at = in_.locate(t.get("sex"), "occupant.sex", "");
    if (o.stature_m.has_value() != o.mass_kg.has_value()) {
      const bool stature = o.stature_m.has_value();
      in_.error(nullptr, stature ? "occupant.mass_kg" : "occupant.stature_m",
                std::string("missing (required with ") +
                    (stature ? "occupant.stature_m" : "occupant.mass_kg") +
                    ": a subject from stature and mass needs both)");
    }
    if (o.stature_m && !o.anthropometry.empty())
      in_.error(t.get("stature_m"), "occupant.stature_m",
                "given with occupant.anthropometry (allowed: one of an anthropometry file or "
                "stature and mass)");
  }

  void occupant(const toml::table& t, OccupantSpec& o) {
    const std::string k = "occupant";
    in_.check_keys(t, k, {"subject",         "anthropometry",   "posture",      "joint_angles_deg",
                          "position_m",      "orientation_deg", "placement",    "seat_cushion",
                          "seat_back",       "seat_track_m",    "seat_gap_m",   "heel_rest",
                          "foot_rest",       "self_contact",    "neutral",      "initial_state",
                          "seat_position",   "stature_m",       "mass_kg",      "sex",
                          "model",           "held_erect",      "hand_load_kg", "tray_kg",
                          "arm_strength_Nm", "joint_scaling"});
    const std::string model_name = in_.text(t, k, "model", std::string(body::name_of(o.model)));
    if (const std::optional<body::ModelKind> m = body::model_named(model_name))
      o.model = *m;
    else
      in_.error(t.get("model"), "occupant.model",
                "\"" + model_name +
                    "\" is not a body model (allowed: " + std::string(body::model_names()) + ")");
    model_ = o.model;
    o.placement = in_.choice(t, k, "placement", o.placement, {"free", "cushion", "seat"});
    o.seat_cushion = in_.text(t, k, "seat_cushion", o.seat_cushion);
    o.seat_back = in_.text(t, k, "seat_back", o.seat_back);
    o.seat_gap_m = in_.number(t, k, "seat_gap_m", o.seat_gap_m, {0, 0.5, "m"});
    o.seat_track_m = in_.number(t, k, "seat_track_m", o.seat_track_m, {-1, 1, "m"});
    o.heel_rest = in_.text(t, k, "heel_rest", o.heel_rest);
    o.foot_rest = in_.text(t, k, "foot_rest", o.foot_rest);
    o.self_contact = in_.boolean(t, k, "self_contact", o.self_contact);
    o.held_erect = in_.boolean(t, k, "held_erect", o.held_erect);
    o.hand_load_kg = in_.number(t, k, "hand_load_kg", o.hand_load_kg, {0, 100, "kg"});
    o.tray_kg = in_.number(t, k, "tray_kg", o.tray_kg, {0, 50, "kg"});
    const std::vector<double> strength =
        in_.numbers(t, k, "arm_strength_Nm", {o.arm_strength_Nm.begin(), o.arm_strength_Nm.end()},
                    {1, 1000, "N m"});
    if (strength.size() == 3)
      std::copy(strength.begin(), strength.end(), o.arm_strength_Nm.begin());
    else
      in_.error(t.get("arm_strength_Nm"), "occupant.arm_strength_Nm",
                "is not [shoulder, elbow, wrist] (allowed: three numbers, 1 to 1000 N m)");
    o.neutral = in_.choice(t, k, "neutral", o.neutral, {"anatomical", "initial"});
    o.joint_scaling = in_.choice(t, k, "joint_scaling", o.joint_scaling, {"none", "mass"});
    o.seat_position = in_.choice(t, k, "seat_position", o.seat_position,
                                 {"undefined", "front_left", "front_middle", "front_right",
                                  "rear_left", "rear_middle", "rear_right"});
    o.subject = in_.text(t, k, "subject", o.model == body::ModelKind::huston17 ? "m50" : o.subject);
    o.anthropometry = in_.text(t, k, "anthropometry", o.anthropometry);
    stature_and_mass(t, o);
    if (!o.anthropometry.empty()) {
      const std::filesystem::path p(o.anthropometry);
      o.anthropometry_path =
          p.is_absolute() ? p.string() : (std::filesystem::path(file_).parent_path() / p).string();
    }
    o.initial_state = in_.text(t, k, "initial_state", o.initial_state);
    if (!o.initial_state.empty()) {
      const std::filesystem::path p(o.initial_state);
      o.initial_state_path =
          p.is_absolute() ? p.string() : (std::filesystem::path(file_).parent_path() / p).string();
      o.initial_state_given_at = in_.locate(t.get("initial_state"), "occupant.initial_state", "");
      if (const auto problem = io::input_file_problem(o.initial_state_path))
        in_.error(t.get("initial_state"), "occupant.initial_state",
                  "\"" + o.initial_state + "\" " + *problem + " (looked for " +
                      o.initial_state_path +
                      "; allowed: a settled-state file from occsim settle, relative to the "
                      "scene's folder)");
    }
    o.posture = in_.text(t, k, "posture", o.posture);
    o.position_m = in_.vector3(t, k, "position_m", o.position_m, kPositionM);
    o.orientation_rad = kRadPerDeg * in_.vector3(t, k, "orientation_deg",
                                                 o.orientation_rad / kRadPerDeg, kAngleDeg);
    const toml::table& angles = in_.table(t, k, "joint_angles_deg");
    const std::string ak = dotted(k, "joint_angles_deg");
    for (const auto& [key, node] : angles) {
      const std::optional<body::Joint> j = model_joint(model_, key.str());
      if (!j) {
        in_.error(&node, dotted(ak, key.str()),
                  "unknown joint (allowed: " + body::joint_names_of(model_) + ")");
        continue;
      }
      o.joint_angles_rad[body::index_of(*j)] =
          kRadPerDeg * in_.vector3(angles, ak, key.str(), Eigen::Vector3d::Zero(), kAngleDeg);
    }
  }

  void sim(const toml::table& t, SimSpec& s) {
    const std::string k = "sim";
    in_.check_keys(t, k,
                   {"gravity_mps2", "time_step_s", "duration_s", "sample_rate_hz", "colliders",
                    "max_speed_mps", "max_angular_speed_rad_s"});
    s.gravity_mps2 = in_.vector3(t, k, "gravity_mps2", s.gravity_mps2, kGravity);
    s.time_step_s = in_.number(t, k, "time_step_s", s.time_step_s, kTimeStep);
    s.duration_s = in_.number(t, k, "duration_s", s.duration_s, kDuration);
    s.duration_given_at = in_.locate(t.get("duration_s"), "sim.duration_s", "");
    s.sample_rate_hz = in_.number(t, k, "sample_rate_hz", s.sample_rate_hz, kSampleRate);
    s.colliders = in_.boolean(t, k, "colliders", s.colliders);
    s.limits.max_speed_mps = in_.number(t, k, "max_speed_mps", s.limits.max_speed_mps, kSpeedLimit);
    s.limits.max_angular_speed_rad_s =
        in_.number(t, k, "max_angular_speed_rad_s", s.limits.max_angular_speed_rad_s, kSpinLimit);
    const double steps = 1.0 / (s.sample_rate_hz * s.time_step_s);
    // Sample instants must fall on steps: 1e-6 of a step absorbs decimal round-off only.
    if (std::round(steps) < 1 || std::abs(steps - std::round(steps)) > 1e-6 * steps) {
      std::ostringstream problem;
      problem << s.sample_rate_hz << " Hz does not divide the step rate " << 1.0 / s.time_step_s
              << " Hz (allowed: 1 / (n * sim.time_step_s) for a whole number n >= 1)";
      in_.error(t.get("sample_rate_hz") ? t.get("sample_rate_hz") : t.get("time_step_s"),
                "sim.sample_rate_hz", problem.str());
    }
  }

  void motion(const toml::table& t, engine::Maneuver& m) {
    const std::string k = "motion";
    in_.check_keys(t, k, {"repeat", "reverse", "period_s", "hold_other_joints", "phase"});
    m.repeat = in_.integer(t, k, "repeat", m.repeat, kRepeat);
    m.reverse = in_.boolean(t, k, "reverse", m.reverse);
    m.period_s = in_.number(t, k, "period_s", m.period_s, kPhaseTime);
    m.hold_other_joints = in_.boolean(t, k, "hold_other_joints", m.hold_other_joints);
    const toml::array* array = in_.tables(t.get("phase"), "motion.phase");
    if (array == nullptr) return;
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::table& p = *array->get(i)->as_table();
      const std::string pk = "motion.phase." + std::to_string(i);
      in_.check_keys(p, pk,
                     {"joints", "start_s", "end_s", "flexion_deg", "abduction_deg", "twist_deg"});
      engine::MotionPhase phase;
      phase.start_s = in_.number(p, pk, "start_s", 0, kPhaseTime);
      phase.end_s = in_.number(p, pk, "end_s", 0, kPhaseTime);
      bool any_target = false;
      for (int axis = 0; axis < 3; ++axis) {
        const std::string key = std::string(engine::anatomical_axis_name(axis)) + "_deg";
        if (p.contains(key)) {
          phase.target_rad[axis] = kRadPerDeg * in_.number(p, pk, key, 0, kAngleDeg);
          any_target = true;
        }
      }
      if (!any_target)
        in_.error(array->get(i), pk,
                  "has no target (allowed: at least one of flexion_deg, abduction_deg, "
                  "twist_deg)");
      const std::vector<std::string> names = in_.strings(p, pk, "joints", {});
      if (names.empty())
        in_.error(p.get("joints") ? p.get("joints") : array->get(i), dotted(pk, "joints"),
                  "names no joint (allowed: a list of " + body::joint_names_of(model_) + ")");
      for (const std::string& n : names) {
        const std::optional<body::Joint> j = model_joint(model_, n);
        if (!j) {
          in_.error(p.get("joints"), dotted(pk, "joints"),
                    "\"" + n + "\" is not a joint (allowed: " + body::joint_names_of(model_) + ")");
          continue;
        }
        phase.joint = *j;
        m.phases.push_back(phase);
        phase_index_.push_back(static_cast<int>(i));
      }
    }
    phases_ = array;
  }

  void drag(const toml::table& t, DragSpec& d) {
    const std::string k = "drag";
    in_.check_keys(t, k, {"enabled", "fluid_density_kg_m3", "drag_coefficient", "segments"});
    d.enabled = in_.boolean(t, k, "enabled", d.enabled);
    d.fluid.density_kg_m3 =
        in_.number(t, k, "fluid_density_kg_m3", d.fluid.density_kg_m3, kDensity);
    d.fluid.drag_coefficient =
        in_.number(t, k, "drag_coefficient", d.fluid.drag_coefficient, kDragCoefficient);
    if (!t.contains("segments")) return;
    d.segments.fill(false);
    for (const std::string& n : in_.strings(t, k, "segments", {})) {
      const std::optional<body::Segment> s = model_segment(model_, n);
      if (s)
        d.segments[body::index_of(*s)] = true;
      else
        in_.error(t.get("segments"), "drag.segments",
                  "\"" + n + "\" is not a segment (allowed: " + segment_list(model_) + ")");
    }
  }

  void render(const toml::table& t, const SimSpec& sim, RenderSpec& r) {
    const std::string k = "render";
    in_.check_keys(t, k,
                   {"enabled", "fps", "width", "height", "camera", "camera_position_m",
                    "camera_target_m", "fov_deg"});
    r.enabled = in_.boolean(t, k, "enabled", r.enabled);
    r.fps = in_.number(t, k, "fps", r.fps, {1, 1e5, "frames per simulated second"});
    r.width = in_.integer(t, k, "width", r.width, {16, 7680, "pixels"});
    r.height = in_.integer(t, k, "height", r.height, {16, 4320, "pixels"});
    r.camera =
        in_.choice(t, k, "camera", r.camera,
                   std::vector<std::string_view>(kCameraPresets.begin(), kCameraPresets.end()));
    r.camera_position_m =
        in_.vector3(t, k, "camera_position_m", r.camera_position_m, {-100, 100, "m"});
    r.camera_target_m = in_.vector3(t, k, "camera_target_m", r.camera_target_m, {-100, 100, "m"});
    r.fov_deg = in_.number(t, k, "fov_deg", r.fov_deg, {5, 120, "deg"});
    const double steps = 1.0 / (r.fps * sim.time_step_s);
    if (std::round(steps) < 1 || std::abs(steps - std::round(steps)) > 1e-6 * steps) {
      std::ostringstream problem;
      problem << r.fps << " frames/s does not divide the step rate " << 1.0 / sim.time_step_s
              << " Hz (allowed: 1 / (n * sim.time_step_s) for a whole number n >= 1)";
      in_.error(t.get("fps") ? t.get("fps") : t.get("enabled"), "render.fps", problem.str());
    }
  }

  void output(const toml::table& t, const SimSpec& sim, engine::ChannelGroups& g, bool& isomme,
              std::string& channels_format, std::string& csv_precision) {
    in_.check_keys(t, "output",
                   {"channels", "isomme", "channels_format", "channels_csv_precision"});
    isomme = in_.boolean(t, "output", "isomme", isomme);
    channels_format = in_.choice(t, "output", "channels_format", channels_format, {"csv", "npz"});
    csv_precision =
        in_.choice(t, "output", "channels_csv_precision", csv_precision, {"float32", "float64"});
    if (!t.contains("channels")) return;
    g = {false, false, false, false};
    for (const std::string& n : in_.strings(t, "output", "channels", {})) {
      if (n == "segments")
        g.segments = true;
      else if (n == "joints")
        g.joints = true;
      else if (n == "whole_body")
        g.whole_body = true;
      else if (n == "crash")
        g.crash = true;
      else
        in_.error(
            t.get("channels"), "output.channels",
            "\"" + n + "\" is not a channel group (allowed: segments, joints, whole_body, crash)");
    }
    // SAE J211: CFC 1000 channels need at least 10 kHz.
    if (g.crash && sim.sample_rate_hz < kCrashSampleRateHz)
      in_.error(t.get("channels"), "output.channels",
                "the crash channels need sim.sample_rate_hz >= 10000 for CFC 1000 filtering "
                "(SAE J211); it is " +
                    number_text(sim.sample_rate_hz) + " Hz (allowed: 10000 Hz or more)");
  }

  // Checks what needs the occupant's body (subject, posture, maneuver closure, damping
  // stability), and scales the default joint resistance to it.
  void check_with_body(const toml::table& root, Scene& s) {
    const toml::table* occupant_table = root["occupant"].as_table();
    const toml::table& occ = occupant_table ? *occupant_table : root;
    const std::optional<std::string> unreadable =
        s.occupant.anthropometry.empty() ? std::nullopt
                                         : io::input_file_problem(s.occupant.anthropometry_path);
    if (unreadable) {
      in_.error(occ.get("anthropometry"), "occupant.anthropometry",
                "\"" + s.occupant.anthropometry + "\" " + *unreadable + " (looked for " +
                    s.occupant.anthropometry_path +
                    "; allowed: an anthropometry TOML file, relative to the scene's folder)");
      return;
    }
    body::BodyModel model;
    try {
      model = occupant_model(s.occupant, file_);
    } catch (const InputError& e) {
      for (Diagnostic d : e.diagnostics()) {
        // A bad subject name is this scene's problem; a bad anthropometry file reports itself.
        if (d.key == "occupant.subject") {
          const toml::node* n = occ.get("subject");
          in_.error(n, d.key, d.problem);
        } else {
          extra_.push_back(std::move(d));
        }
      }
      if (!extra_.empty()) throw InputError(extra_);
      return;
    }
    // occupant.joint_scaling = "mass": the defaults, the p50's, scaled to this body's mass, the
    // scene's own [joints] values over them as given (read again: they were checked above).
    if (s.occupant.joint_scaling == "mass")
      s.joint_resistance_mass_ratio = model.mass_kg / default_joint_resistance_mass_kg();
    if (s.joint_resistance_mass_ratio != 1) {
      for (body::Joint j : body::all_joints())
        s.joints[body::index_of(j)] = engine::scaled_joint_resistance(
            default_joint_resistance(model_)[body::index_of(j)], s.joint_resistance_mass_ratio);
      joints(in_.table(root, "", "joints"), s.joints);
    }
    // Surfaces the occupant is placed on or rests its feet on must exist.
    const bool seated = s.occupant.placement != "free";
    const std::tuple<const char*, const std::string*, bool, const char*> named[] = {
        {"seat_cushion", &s.occupant.seat_cushion, seated,
         "for placement = \"seat\" or \"cushion\""},
        {"seat_back", &s.occupant.seat_back, s.occupant.placement == "seat",
         "for placement = \"seat\""},
        {"heel_rest", &s.occupant.heel_rest, !s.occupant.heel_rest.empty(), "or \"\" for none"},
        {"foot_rest", &s.occupant.foot_rest, !s.occupant.foot_rest.empty(), "or \"\" for none"}};
    for (const auto& [key, name, needed, when] : named) {
      if (!needed) continue;
      bool found = false;
      for (const SurfaceSpec& surface : s.surfaces) found |= surface.name == *name;
      if (!found)
        in_.error(occ.get(key) ? occ.get(key) : occ.get("placement"),
                  std::string("occupant.") + key,
                  "\"" + *name +
                      "\" is not a [[surface]] name (allowed: the names of the scene's surfaces, " +
                      when + ")");
    }
    check_gait(root, s);
    if (!body::named_posture(s.occupant.posture, model)) {
      in_.error(occ.get("posture"), "occupant.posture",
                "\"" + s.occupant.posture +
                    "\" is not a named posture (allowed: guide_1 ... guide_31, naa_1 ... naa_7)");
      return;
    }
    for (const engine::ManeuverProblem& p :
         engine::find_maneuver_problems(s.motion, initial_joint_angles_rad(model, s.occupant))) {
      if (p.phase < 0) {
        in_.error(root["motion"].as_table() ? root["motion"].as_table()->get(p.key) : nullptr,
                  dotted("motion", p.key), p.message);
        continue;
      }
      const int i = phase_index_[p.phase];
      const toml::table& pt = *phases_->get(i)->as_table();
      const std::string pk = "motion.phase." + std::to_string(i);
      const std::string key = p.key == "joint" ? "joints" : p.key;
      in_.error(pt.get(key) ? pt.get(key) : phases_->get(i), dotted(pk, key), p.message);
    }
    std::array<bool, body::kJointCount> damping_stable{};
    for (const body::JointModel& jm : model.joints) {
      const body::Joint j = jm.joint;
      // A terminal child feels this joint alone (engine/joint_axis_inertia.h).
      const double inertia =
          std::min(model.segment(jm.parent).principal_inertia_kg_m2.minCoeff(),
                   (model.is_terminal(jm.child) ? 2.0 : 1.0) *
                       model.segment(jm.child).principal_inertia_kg_m2.minCoeff());
      const engine::JointResistance& r = s.joints[body::index_of(j)];
      const double c = engine::effective_damping_Nms_per_rad(r);
      damping_stable[body::index_of(j)] = c * s.sim.time_step_s / inertia <= kDampingStabilityLimit;
      if (damping_stable[body::index_of(j)]) continue;
      std::ostringstream problem;
      problem << c << " N m s/rad (damping plus friction / friction speed) makes explicit "
              << "integration unstable at sim.time_step_s = " << s.sim.time_step_s
              << " s (allowed: 0 to " << kDampingStabilityLimit * inertia / s.sim.time_step_s
              << " N m s/rad, set by the limiting inertia " << inertia
              << " kg m^2: the lighter segment's smallest, a hand's or foot's counted twice as "
              << "it feels one joint; or a smaller time step)";
      const toml::table* jt = joint_table(root, j);
      in_.error(jt ? jt->get("damping_Nms_per_rad") : nullptr,
                "joints." + std::string(body::name_of(j)) + ".damping_Nms_per_rad", problem.str());
    }
    check_stop_stability(root, s, model, damping_stable);
    check_slide_stability(root, s, model);
  }

  // Returns the scene's own [joints.<j>] table, or nullptr where it sets none.
  static const toml::table* joint_table(const toml::table& root, body::Joint j) {
    const toml::table* joints = root["joints"].as_table();
    return joints ? (*joints)[body::name_of(j)].as_table() : nullptr;
  }

  // Rejects a sliding joint's law that explicit integration cannot hold at the scene's time step
  // for the lighter of the two segments it joins: c dt / m and k dt^2 / m at most 1 per axis.
  void check_slide_stability(const toml::table& root, const Scene& s,
                             const body::BodyModel& model) {
    const double dt = s.sim.time_step_s;
    for (const body::JointModel& jm : model.joints) {
      const engine::JointResistance& r = s.joints[body::index_of(jm.joint)];
      const double mass_kg =
          std::min(model.segment(jm.parent).mass_kg, model.segment(jm.child).mass_kg);
      const std::string jk = "joints." + std::string(body::name_of(jm.joint));
      const toml::table* jt = joint_table(root, jm.joint);
      const auto check = [&](const char* key, const Eigen::Vector3d& value, double most,
                             const char* unit) {
        if (value.maxCoeff() <= most) return;
        std::ostringstream problem;
        problem << value.maxCoeff() << " " << unit << " makes explicit integration of the slide "
                << "unstable at sim.time_step_s = " << dt << " s (allowed: 0 to " << most << " "
                << unit << " on each axis, set by the lighter segment's mass " << mass_kg
                << " kg; or a smaller time step)";
        in_.error(jt && jt->get(key) ? jt->get(key) : jt, jk + "." + key, problem.str());
      };
      check("slide_stiffness_N_per_m", r.slide_stiffness_N_per_m,
            kStiffnessStabilityLimit * mass_kg / (dt * dt), "N/m");
      check("slide_damping_Ns_per_m", r.slide_damping_Ns_per_m,
            kDampingStabilityLimit * mass_kg / dt, "N s/m");
    }
  }

  // A walker walks on a level floor of the scene's, every joint's motion prescribed
  // (engine/walk_plan.h).
  void check_gait(const toml::table& root, const Scene& s) {
    if (s.motion.gait.stride_s <= 0) return;
    const toml::table* gait = root["gait"].as_table();
    const SurfaceSpec* floor = nullptr;
    for (const SurfaceSpec& surface : s.surfaces)
      if (surface.name == s.gait.floor) floor = &surface;
    if (!floor)
      in_.error(gait->get("floor") ? gait->get("floor") : gait, "gait.floor",
                "\"" + s.gait.floor +
                    "\" is not a [[surface]] name (allowed: the name of the scene's level floor)");
    else if (floor->normal.normalized().dot(Eigen::Vector3d(0, 0, -1)) < 1 - 1e-9 ||
             floor->tilt_deg != 0)
      in_.error(gait->get("floor") ? gait->get("floor") : gait, "gait.floor",
                "\"" + s.gait.floor +
                    "\" is not level (allowed: a surface with normal = [0, 0, -1] and no tilt: "
                    "the walker's floor)");
    if (!s.motion.hold_other_joints)
      in_.error(
          root["motion"].as_table() ? root["motion"].as_table()->get("hold_other_joints") : gait,
          "motion.hold_other_joints",
          "is false with a [gait] (allowed: true: a walker's every joint follows its "
          "prescribed motion, the floor's reaction follows from it)");
  }

  // Rejects end-of-range stops whose stiffest (linear) part explicit integration cannot hold at
  // the scene's time step about that axis (for joints whose own damping passed its check: one
  // problem, one message). Their tissue damping is capped instead (engine/joint_resistance.h).
  void check_stop_stability(const toml::table& root, const Scene& s, const body::BodyModel& model,
                            const std::array<bool, body::kJointCount>& damping_stable) {
    const double dt = s.sim.time_step_s;
    for (const body::JointModel& jm : model.joints) {
      const body::Joint j = jm.joint;
      if (!damping_stable[body::index_of(j)]) continue;
      const engine::JointResistance& r = s.joints[body::index_of(j)];
      const std::string jk = "joints." + std::string(body::name_of(j));
      const toml::table* jt = joint_table(root, j);
      for (int axis = 0; axis < 3; ++axis) {
        const std::string ak = jk + "." + engine::anatomical_axis_name(axis);
        for (int e = 0; e < 2; ++e) {
          const engine::StopEnd& end = r.axes[axis].stop[e];
          const double inertia = engine::stop_inertia_kg_m2(model, j, r, axis, e);
          // The linear part's slope: the stiffest the stop gets.
          const double k = engine::stop_stiffness_Nm_per_rad(end, r.stop_max_moment_Nm, INFINITY);
          if (k * dt * dt / inertia <= kStiffnessStabilityLimit) continue;
          std::ostringstream problem;
          problem << "the stop stiffens to " << k
                  << " N m/rad beyond stop_max_moment_Nm = " << r.stop_max_moment_Nm
                  << " N m, more than explicit integration holds at "
                  << "sim.time_step_s = " << dt << " s about this axis (allowed: up to "
                  << kStiffnessStabilityLimit * inertia / (dt * dt) << " N m/rad for the "
                  << "limiting inertia " << inertia << " kg m^2, the lighter segment's about "
                  << "this axis, a hand's or foot's counted twice: a larger growth angle, a "
                  << "smaller stop_max_moment_Nm or a smaller time step)";
          const toml::node* here = nullptr;
          if (jt) {
            const toml::node* axis_table = jt->get(engine::anatomical_axis_name(axis));
            here = axis_table && axis_table->as_table()
                       ? axis_table->as_table()->get("stop_growth_deg")
                       : nullptr;
            if (!here) here = jt;
          }
          in_.error(here, ak + ".stop_growth_deg", problem.str());
          break;
        }
      }
    }
  }

  std::string file_;
  TomlReader in_;
  body::ModelKind model_;  // the occupant's model: which joint and segment names exist
  const toml::array* phases_ = nullptr;
  std::vector<int> phase_index_;  // [[motion.phase]] block of each expanded phase
  std::vector<Diagnostic> extra_;
};

// Copies into `into` every key of `base` it lacks, merging tables key by key (arrays and values
// of `into` win: `belt = []` removes a base's belts).
void merge_missing(toml::table& into, const toml::table& base) {
  for (const auto& [key, node] : base) {
    toml::node* mine = into.get(key);
    // C++17 lambdas cannot capture structured bindings: name the key first.
    const toml::key& name = key;
    if (mine == nullptr)
      node.visit([&](const auto& v) { into.insert(name, v); });
    else if (mine->is_table() && node.is_table())
      merge_missing(*mine->as_table(), *node.as_table());
  }
}

// The arrays of tables a scene may extend from its base (scene.extend).
constexpr std::array<std::string_view, 5> kExtendable = {"column", "surface", "belt", "airbag",
                                                         "mesh"};

// Puts before each array of tables that root's scene.extend names the base's entries whose names
// root's entries do not take (so a derived scene adds surfaces, or replaces one by its name).
void extend_arrays(toml::table& root, const toml::table& base, const std::string& source) {
  const toml::node* extend = root.at_path("scene.extend").node();
  if (extend == nullptr) return;
  const toml::array* keys = extend->as_array();
  const auto fail = [&](const std::string& problem) {
    throw InputError({{source, line_of(*extend), "scene.extend", problem}});
  };
  std::string allowed;
  for (std::string_view k : kExtendable) allowed += (allowed.empty() ? "" : ", ") + std::string(k);
  if (keys == nullptr) fail(shown(*extend) + " is not a list (allowed: a list of " + allowed + ")");
  for (const toml::node& k : *keys) {
    const std::optional<std::string> key = k.value<std::string>();
    if (!key || std::find(kExtendable.begin(), kExtendable.end(), *key) == kExtendable.end())
      fail(shown(k) + " cannot be extended (allowed: " + allowed + ")");
    const toml::array* from_base = base.get_as<toml::array>(*key);
    toml::array* mine = root.get_as<toml::array>(*key);
    if (from_base == nullptr || mine == nullptr) continue;
    const auto name_of_entry = [](const toml::node& n) {
      const toml::table* t = n.as_table();
      return t ? t->get_as<std::string>("name") : nullptr;
    };
    toml::array merged;
    for (const toml::node& b : *from_base) {
      bool replaced = false;
      if (const toml::value<std::string>* bn = name_of_entry(b))
        for (const toml::node& m : *mine)
          if (const toml::value<std::string>* mn = name_of_entry(m))
            replaced = replaced || mn->get() == bn->get();
      if (!replaced) merged.push_back(b);
    }
    for (const toml::node& m : *mine) merged.push_back(m);
    *mine = std::move(merged);
  }
}

// Returns the scene table of `source` with its base scenes (scene.base, a file relative to it)
// merged in, at most `depth` levels deep; `base_files` receives the bases' paths.
toml::table with_bases(toml::table root, const std::string& source, int depth,
                       std::vector<std::string>& base_files) {
  const toml::node* base = root.at_path("scene.base").node();
  if (base == nullptr) return root;
  const std::optional<std::string> name = base->value<std::string>();
  const auto fail = [&](const std::string& problem) {
    throw InputError({{source, line_of(*base), "scene.base", problem}});
  };
  if (!name) fail(shown(*base) + " is not a file name (allowed: a scene file)");
  if (depth == 0) fail("bases nest too deep (allowed: at most 4 levels)");
  const std::filesystem::path p(*name);
  const std::string path =
      p.is_absolute() ? p.string() : (std::filesystem::path(source).parent_path() / p).string();
  const io::InputFile text = io::read_input_file(path);
  if (!text.bytes)
    fail("\"" + *name + "\" " + text.problem + " (looked for " + path +
         "; allowed: a scene file)");
  base_files.push_back(path);
  toml::table base_root = with_bases(parse_toml(*text.bytes, path), path, depth - 1, base_files);
  // The scene keeps its own identity: its name defaults to its own file stem.
  if (toml::table* meta = base_root["scene"].as_table())
    for (const char* own : {"base", "name", "description", "extend"}) meta->erase(own);
  extend_arrays(root, base_root, source);
  merge_missing(root, base_root);
  return root;
}

}  // namespace

const std::array<engine::JointResistance, body::kJointCount>& default_joint_resistance(
    body::ModelKind model) {
  // Reads an asset's [joints] over `r` (for the model's joint names).
  const auto read = [](const char* asset, body::ModelKind kind,
                       std::array<engine::JointResistance, body::kJointCount>& r) {
    const std::string source = std::string("assets/") + asset;
    const toml::table root = parse_toml(*embedded_asset(asset), source);
    SceneReader reader(source, kind);
    reader.reader().check_keys(root, "", {"joints"});
    reader.joints(reader.reader().table(root, "", "joints"), r);
    reader.reader().throw_if_any();
  };
  static const auto hanavan = [&] {
    std::array<engine::JointResistance, body::kJointCount> r{};
    read(kResistanceAsset, body::ModelKind::hanavan15, r);
    return r;
  }();
  if (model != body::ModelKind::huston17) return hanavan;
  // Read at the first huston17 scene only (a Hanavan run does not parse Huston's spine).
  static const auto huston = [&] {
    std::array<engine::JointResistance, body::kJointCount> r = hanavan;
    read(kHustonSpineAsset, body::ModelKind::huston17, r);
    return r;
  }();
  return huston;
}

double default_joint_resistance_mass_kg() {
  static const double mass_kg = occupant_model(OccupantSpec{}, "").mass_kg;
  return mass_kg;
}

Scene parse_scene(std::string_view toml_text, const std::string& source,
                  const std::vector<std::string>& overrides) {
  std::vector<std::string> base_files;
  toml::table root = with_bases(parse_toml(toml_text, source), source, 4, base_files);
  std::vector<std::string> keys;
  std::vector<Diagnostic> problems = apply_overrides(root, overrides, keys);
  if (!problems.empty()) throw InputError(std::move(problems));
  SceneReader reader(source);
  reader.reader().set_override_keys(std::move(keys));
  if (!base_files.empty()) reader.reader().set_base_file(base_files.front());
  return reader.scene(root);
}

Scene read_scene_file(const std::string& path, const std::vector<std::string>& overrides) {
  return parse_scene(read_input_file(path, "a readable TOML file"), path, overrides);
}

}  // namespace occsim::scenes
