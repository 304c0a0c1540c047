#include "scenes/scene_writer.h"

#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "engine/joint_angles.h"
#include "io/content_hash.h"

namespace occsim::scenes {
namespace {

// Returns an angle in degrees rounded to 1e-9 deg, so that 30 deg read and written stays 30.
double degrees(double rad) { return std::round(rad * (180.0 / M_PI) * 1e9) / 1e9; }

Eigen::Vector3d degrees(const Eigen::Vector3d& rad) {
  return {degrees(rad.x()), degrees(rad.y()), degrees(rad.z())};
}

toml::array array3(const Eigen::Vector3d& v) { return toml::array{v.x(), v.y(), v.z()}; }

toml::table occupant_table(const OccupantSpec& o) {
  toml::table t{{"model", std::string(body::name_of(o.model))},
                {"subject", o.subject},
                // Absolute, so that the resolved scene runs from the run directory too.
                {"anthropometry", o.anthropometry.empty()
                                      ? std::string()
                                      : std::filesystem::absolute(o.anthropometry_path).string()},
                {"initial_state", o.initial_state.empty()
                                      ? std::string()
                                      : std::filesystem::absolute(o.initial_state_path).string()},
                {"posture", o.posture},
                {"position_m", array3(o.position_m)},
                {"orientation_deg", array3(degrees(o.orientation_rad))},
                {"placement", o.placement},
                {"seat_cushion", o.seat_cushion},
                {"seat_back", o.seat_back},
                {"seat_track_m", o.seat_track_m},
                {"seat_gap_m", o.seat_gap_m},
                {"heel_rest", o.heel_rest},
                {"foot_rest", o.foot_rest},
                {"self_contact", o.self_contact},
                {"held_erect", o.held_erect},
                {"hand_load_kg", o.hand_load_kg},
                {"tray_kg", o.tray_kg},
                {"arm_strength_Nm",
                 toml::array{o.arm_strength_Nm[0], o.arm_strength_Nm[1], o.arm_strength_Nm[2]}},
                {"neutral", o.neutral},
                {"joint_scaling", o.joint_scaling},
                {"seat_position", o.seat_position}};
  toml::table angles;
  for (body::Joint j : body::joints_of(o.model))
    if (const auto& a = o.joint_angles_rad[body::index_of(j)])
      angles.insert(body::name_of(j), array3(degrees(*a)));
  t.insert("joint_angles_deg", std::move(angles));
  if (o.stature_m && o.mass_kg) {
    t.insert("stature_m", *o.stature_m);
    t.insert("mass_kg", *o.mass_kg);
    t.insert("sex", o.sex);
  }
  return t;
}

toml::table sim_table(const SimSpec& s) {
  return toml::table{{"gravity_mps2", array3(s.gravity_mps2)},
                     {"time_step_s", s.time_step_s},
                     {"duration_s", s.duration_s},
                     {"sample_rate_hz", s.sample_rate_hz},
                     {"colliders", s.colliders},
                     {"max_speed_mps", s.limits.max_speed_mps},
                     {"max_angular_speed_rad_s", s.limits.max_angular_speed_rad_s}};
}

toml::table joints_table(const std::array<engine::JointResistance, body::kJointCount>& joints,
                         body::ModelKind model) {
  toml::table t;
  for (body::Joint j : body::joints_of(model)) {
    const engine::JointResistance& r = joints[body::index_of(j)];
    toml::table jt{{"damping_Nms_per_rad", r.damping_Nms_per_rad},
                   {"friction_Nm", r.friction_Nm},
                   {"stop_max_moment_Nm", r.stop_max_moment_Nm},
                   {"stop_damping_time_s", r.stop_damping_time_s},
                   {"slide_stiffness_N_per_m", array3(r.slide_stiffness_N_per_m)},
                   {"slide_damping_Ns_per_m", array3(r.slide_damping_Ns_per_m)}};
    for (int axis = 0; axis < 3; ++axis) {
      const engine::AxisResistance& a = r.axes[axis];
      toml::table at{{"min_deg", degrees(a.min_rad)},
                     {"max_deg", degrees(a.max_rad)},
                     {"neutral_deg", degrees(a.neutral_rad)},
                     {"stiffness_Nm_per_rad", a.stiffness_Nm_per_rad},
                     {"stop_Nm", toml::array{a.stop[0].moment_Nm, a.stop[1].moment_Nm}},
                     {"stop_growth_deg",
                      toml::array{degrees(a.stop[0].growth_rad), degrees(a.stop[1].growth_rad)}}};
      for (int end = 0; end < 2; ++end) {
        const engine::LimitShift& s = a.shift[end];
        if (s.axis < 0) continue;
        toml::table st{{"axis", engine::anatomical_axis_name(s.axis)},
                       {"from_deg", degrees(s.from_rad)},
                       {"to_deg", degrees(s.to_rad)},
                       {"by_deg", degrees(s.shift_rad)}};
        st.is_inline(true);
        at.insert(end == 0 ? "min_shift" : "max_shift", std::move(st));
      }
      at.is_inline(true);
      jt.insert(engine::anatomical_axis_name(axis), std::move(at));
    }
    t.insert(body::name_of(j), std::move(jt));
  }
  return t;
}

toml::table motion_table(const engine::Maneuver& m) {
  toml::table t{{"repeat", m.repeat},
                {"reverse", m.reverse},
                {"period_s", m.period_s},
                {"hold_other_joints", m.hold_other_joints}};
  toml::array phases;
  for (const engine::MotionPhase& p : m.phases) {
    toml::table pt{{"joints", toml::array{std::string(body::name_of(p.joint))}},
                   {"start_s", p.start_s},
                   {"end_s", p.end_s}};
    for (int axis = 0; axis < 3; ++axis)
      if (p.target_rad[axis])
        pt.insert(std::string(engine::anatomical_axis_name(axis)) + "_deg",
                  degrees(*p.target_rad[axis]));
    phases.push_back(std::move(pt));
  }
  t.insert("phase", std::move(phases));
  return t;
}

toml::table drag_table(const DragSpec& d, body::ModelKind model) {
  toml::array segments;
  for (body::Segment s : body::segments_of(model))
    if (d.segments[body::index_of(s)]) segments.push_back(std::string(body::name_of(s)));
  return toml::table{{"enabled", d.enabled},
                     {"fluid_density_kg_m3", d.fluid.density_kg_m3},
                     {"drag_coefficient", d.fluid.drag_coefficient},
                     {"segments", std::move(segments)}};
}

toml::array numbers(const std::vector<double>& v) {
  toml::array a;
  for (double x : v) a.push_back(x);
  return a;
}

std::string absolute(const std::string& path) {
  return path.empty() ? path : std::filesystem::absolute(path).string();
}

toml::table gait_table(const Scene& scene) {
  if (scene.gait.table.empty()) return {};
  return toml::table{{"table", absolute(scene.gait.table_path)},
                     {"stride_s", scene.motion.gait.stride_s},
                     {"toe_off_percent", scene.gait.toe_off_percent},
                     {"floor", scene.gait.floor}};
}

const char* shape_name(engine::PulseShape s) {
  switch (s) {
    case engine::PulseShape::half_sine:
      return "half_sine";
    case engine::PulseShape::haversine:
      return "haversine";
    case engine::PulseShape::trapezoid:
      return "trapezoid";
    case engine::PulseShape::table:
      return "table";
    case engine::PulseShape::none:
      break;
  }
  return "none";
}

toml::table pulse_table(const PulseFileSpec& p) {
  const engine::PulseSpec& s = p.spec;
  return toml::table{{"shape", shape_name(s.shape)},
                     {"speed_kmh", s.speed_kmh},
                     {"duration_s", s.duration_s},
                     {"crush_m", s.crush_m},
                     {"rise_s", s.rise_s},
                     {"fall_s", s.fall_s},
                     {"table", absolute(p.table_path)},
                     {"scale_table_to_speed", s.scale_table_to_speed},
                     {"braking_g", s.braking_g},
                     {"start_s", s.start_s}};
}

toml::array columns_array(const std::vector<engine::CollapsingColumn>& columns) {
  toml::array a;
  for (const engine::CollapsingColumn& c : columns)
    a.push_back(toml::table{{"name", c.name},
                            {"axis", array3(c.axis_W)},
                            {"collapse_force_N", c.collapse_force_N},
                            {"damping_Ns_per_m", c.damping_Ns_per_m},
                            {"max_stroke_m", c.max_stroke_m}});
  return a;
}

toml::array grips_array(const std::vector<std::pair<body::Segment, restraints::GripSpec>>& grips) {
  toml::array a;
  for (const auto& [hand, g] : grips)
    a.push_back(toml::table{{"segment", std::string(body::name_of(hand))},
                            {"name", g.name},
                            {"stiffness_N_per_m", g.stiffness_N_per_m},
                            {"damping_Ns_per_m", g.damping_Ns_per_m},
                            {"release_force_N", g.release_force_N}});
  return a;
}

toml::array surfaces_array(const std::vector<SurfaceSpec>& surfaces,
                           const std::vector<engine::CollapsingColumn>& columns) {
  toml::array a;
  for (const SurfaceSpec& s : surfaces) {
    const engine::ContactCharacteristic& c = s.characteristic;
    toml::table t{{"name", s.name},
                  {"point_m", array3(s.point_m)},
                  {"normal", array3(s.normal)},
                  {"tilt_deg", s.tilt_deg},
                  {"size_m", toml::array{s.size_m.x(), s.size_m.y()}},
                  {"depth_m", s.depth_m},
                  {"drawn", s.drawn},
                  {"deflection_m", numbers(c.deflection_m)},
                  {"force_N", numbers(c.force_N)},
                  {"unloading_stiffness_N_per_m", c.unloading_stiffness_N_per_m},
                  {"damping_Ns_per_m", c.damping_Ns_per_m},
                  {"damping_ramp_m", c.damping_ramp_m},
                  {"friction", c.friction_coefficient}};
    if (s.u) t.insert("u", array3(*s.u));
    if (s.column >= 0) t.insert("column", columns[s.column].name);
    a.push_back(std::move(t));
  }
  return a;
}

toml::array airbags_array(const std::vector<restraints::AirbagSpec>& bags) {
  toml::array a;
  for (const restraints::AirbagSpec& b : bags) {
    const restraints::AirbagShapeSpec& s = b.shape;
    const restraints::AirbagGasSpec& g = b.gas;
    a.push_back(toml::table{
        {"name", b.name},
        {"kind", b.kind},
        {"module_m", array3(s.module_W_m)},
        {"deploy", array3(s.deploy_W)},
        {"up", array3(s.up_W)},
        {"semi_axes_m",
         array3({s.depth_semi_axis_m, s.width_semi_axis_m, s.height_semi_axis_m})},
        {"folded_lateral_fraction", s.folded_lateral_fraction},
        {"fire_s", s.fire_s},
        {"unfold_s", s.unfold_s},
        {"inflator_time_s", numbers(g.inflator_time_s)},
        {"inflator_mass_flow_kg_per_s", numbers(g.inflator_mass_flow_kg_per_s)},
        {"inflator_temperature_K", numbers(g.inflator_temperature_K)},
        {"vent_area_m2", g.vent_area_m2},
        {"vent_discharge_coefficient", g.vent_discharge_coefficient},
        {"leak_area_m2", g.leak_area_m2},
        {"cp_J_per_kg_K", g.gas.cp_J_per_kg_K},
        {"cv_J_per_kg_K", g.gas.cv_J_per_kg_K},
        {"ambient_pressure_Pa", g.ambient_pressure_Pa},
        {"ambient_temperature_K", g.ambient_temperature_K},
        {"folded_volume_m3", g.initial_volume_m3}});
  }
  return a;
}

toml::array belts_array(const std::vector<BeltFileSpec>& belts) {
  toml::array a;
  for (const BeltFileSpec& b : belts) {
    toml::array through;
    for (const BeltRoutePoint& p : b.through) {
      toml::table pt;
      if (!p.ring.empty()) {
        pt.insert("ring", p.ring);
        pt.insert("point_m", array3(p.point_m));
      } else if (p.landmark.empty()) {
        pt.insert("segment", std::string(body::name_of(p.segment)));
        pt.insert("point_m", array3(p.point_m));
      } else {
        pt.insert("at", p.landmark);
      }
      pt.insert("slides", p.slides);
      if (p.ring.empty()) pt.insert("rides", p.rides);
      pt.insert("friction_static", p.friction_static);
      pt.insert("friction_dynamic", p.friction_dynamic);
      pt.is_inline(true);
      through.push_back(std::move(pt));
    }
    toml::array spans;
    for (const std::string& n : b.spec.span_names) spans.push_back(n);
    const restraints::RetractorSpec& r = b.spec.retractor;
    toml::table rt{{"enabled", r.enabled},
                   {"lock", r.lock == restraints::LockSensor::time ? "time" : "vehicle"},
                   {"lock_s", r.lock_s},
                   {"lock_decel_g", r.lock_decel_g},
                   {"lock_travel_m", r.lock_travel_m},
                   {"film_spool_m", r.film_spool_m},
                   {"film_spool_force_N", r.film_spool_force_N}};
    rt.is_inline(true);
    const restraints::Pretensioner& pre = b.spec.pretensioner;
    toml::table pt{{"enabled", pre.enabled},
                   {"fire_s", pre.fire_s},
                   {"pull_in_m", pre.pull_in_m},
                   {"duration_s", pre.duration_s},
                   {"force_cap_N", pre.force_cap_N}};
    pt.is_inline(true);
    const restraints::BucklePretensioner& bp = b.spec.buckle_pretensioner;
    toml::table bt{{"enabled", bp.enabled}, {"direction", array3(bp.direction_W)},
                   {"fire_s", bp.fire_s},
                   {"pull_in_m", bp.pull_in_m},
                   {"duration_s", bp.duration_s},
                   {"force_cap_N", bp.force_cap_N}};
    if (bp.enabled) bt.insert("ring", b.buckle_pretensioner_ring);
    bt.is_inline(true);
    const restraints::LoadLimiter& l = b.spec.load_limiter;
    toml::table lt{{"enabled", l.enabled},
                   {"payout_m", numbers(l.payout_m)},
                   {"payout_force_N", numbers(l.force_N)}};
    if (std::isfinite(l.switch_s)) {
      lt.insert("switch_s", l.switch_s);
      lt.insert("switched_force_N", l.switched_force_N);
    }
    lt.is_inline(true);
    toml::table belt{{"name", b.name},
                     {"from_m", array3(b.from_W_m)},
                     {"to_m", array3(b.to_W_m)},
                     {"through", std::move(through)},
                     {"spans", std::move(spans)},
                     {"damping_Ns_per_m", b.spec.damping_Ns_per_m},
                     {"slack_m", b.spec.slack_m},
                     {"retractor", std::move(rt)},
                     {"pretensioner", std::move(pt)},
                     {"buckle_pretensioner", std::move(bt)},
                     {"load_limiter", std::move(lt)}};
    // A linear webbing is written as it is read (belt_file.cpp): its one point at unit strain
    // is its stiffness, which may exceed the force table's range.
    const restraints::WebbingMaterial& m = b.spec.material;
    if (m.strain == std::vector<double>{1}) {
      belt.insert("stiffness_N_per_strain", m.force_N.front());
    } else {
      belt.insert("webbing_strain", numbers(m.strain));
      belt.insert("webbing_force_N", numbers(m.force_N));
    }
    a.push_back(std::move(belt));
  }
  return a;
}

toml::array meshes_array(const std::vector<MeshSpec>& meshes) {
  toml::array a;
  for (const MeshSpec& m : meshes) {
    toml::array hidden;
    for (const std::string& c : m.hidden_from) hidden.push_back(c);
    a.push_back(toml::table{{"file", absolute(m.file_path)},
                            {"hidden_from", std::move(hidden)},
                            {"on", m.on},
                            {"position_m", array3(m.position_m)},
                            {"rotation_deg", array3(degrees(m.rotation_rad))},
                            {"scale", m.scale},
                            {"colour", array3(m.colour)}});
  }
  return a;
}

// Returns a [chest] or [abdomen] table.
toml::table tissue_table(const restraints::SoftTissueSpec& t) {
  return toml::table{{"enabled", t.enabled},
                     {"deflection_m", numbers(t.deflection_m)},
                     {"force_N", numbers(t.force_N)},
                     {"unloading_ratio", t.unloading_ratio},
                     {"damping_Ns_per_m", t.damping_Ns_per_m}};
}

toml::table output_table(const engine::ChannelGroups& g, bool isomme,
                         const std::string& channels_format, const std::string& csv_precision) {
  toml::array channels;
  if (g.segments) channels.push_back("segments");
  if (g.joints) channels.push_back("joints");
  if (g.whole_body) channels.push_back("whole_body");
  if (g.crash) channels.push_back("crash");
  return toml::table{{"channels", std::move(channels)},
                     {"isomme", isomme},
                     {"channels_format", channels_format},
                     {"channels_csv_precision", csv_precision}};
}

toml::table resolved_table(const Scene& scene) {
  return toml::table{
      {"scene", toml::table{{"name", scene.name}, {"description", scene.description}}},
      {"occupant", occupant_table(scene.occupant)},
      {"sim", sim_table(scene.sim)},
      {"joints", joints_table(scene.joints, scene.occupant.model)},
      {"motion", motion_table(scene.motion)},
      {"drag", drag_table(scene.drag, scene.occupant.model)},
      {"pulse", pulse_table(scene.pulse)},
      {"t1_motion", toml::table{{"table", absolute(scene.t1_motion.table_path)}}},
      {"gait", gait_table(scene)},
      {"settle", toml::table{{"max_s", scene.settle.max_s}, {"energy_J", scene.settle.energy_J}}},
      {"column", columns_array(scene.columns)},
      {"grip", grips_array(scene.grips)},
      {"surface", surfaces_array(scene.surfaces, scene.columns)},
      {"belt", belts_array(scene.belts)},
      {"airbag", airbags_array(scene.airbags)},
      {"impactor", toml::table{{"enabled", scene.impactor.enabled},
                               {"target", scene.impactor.target},
                               {"axis", array3(scene.impactor.axis_W)},
                               {"mass_kg", scene.impactor.mass_kg},
                               {"speed_mps", scene.impactor.speed_mps},
                               {"face_diameter_m", scene.impactor.face_diameter_m}}},
      {"chest", tissue_table(scene.chest)},
      {"abdomen", tissue_table(scene.abdomen)},
      {"mesh", meshes_array(scene.meshes)},
      {"render", toml::table{{"enabled", scene.render.enabled},
                             {"fps", scene.render.fps},
                             {"width", scene.render.width},
                             {"height", scene.render.height},
                             {"camera", scene.render.camera},
                             {"camera_position_m", array3(scene.render.camera_position_m)},
                             {"camera_target_m", array3(scene.render.camera_target_m)},
                             {"fov_deg", scene.render.fov_deg}}},
      {"output", output_table(scene.output, scene.isomme, scene.channels_format,
                              scene.channels_csv_precision)}};
}

// Feeds a TOML node to h: its kind, then its value (a number's bits, a text's bytes) or its
// elements in order (a table's keys, each with its value).
void add_node(io::ContentHash& h, const toml::node& node) {
  node.visit([&h](const auto& n) {
    using Node = std::decay_t<decltype(n)>;
    if constexpr (toml::is_table<Node>) {
      h.add_field("table").add_field(std::to_string(n.size()));
      for (const auto& [key, value] : n) {
        h.add_field(key.str());
        add_node(h, value);
      }
    } else if constexpr (toml::is_array<Node>) {
      h.add_field("array").add_field(std::to_string(n.size()));
      for (const toml::node& element : n) add_node(h, element);
    } else if constexpr (toml::is_string<Node>) {
      h.add_field("string").add_field(n.get());
    } else if constexpr (toml::is_floating_point<Node> || toml::is_integer<Node> ||
                         toml::is_boolean<Node>) {
      const auto v = n.get();
      h.add_field(toml::is_floating_point<Node> ? "float"
                  : toml::is_integer<Node>      ? "integer"
                                                : "boolean")
          .add_bits(v);
    } else {  // a date or time: its TOML text
      std::ostringstream text;
      text << n;
      h.add_field("date").add_field(text.str());
    }
  });
}

}  // namespace

std::string resolved_scene_toml(const Scene& scene) {
  const toml::table root = resolved_table(scene);
  std::ostringstream out;
  out << "# Resolved scene: every key of " << scene.file
      << " with the defaults filled in (docs/scenes.md).\n"
      << toml::toml_formatter(root) << '\n';
  return out.str();
}

std::uint64_t resolved_scene_hash(const Scene& scene) {
  io::ContentHash h;
  add_node(h, resolved_table(scene));
  return h.value();
}

}  // namespace occsim::scenes
