#include "scenes/vehicle_file.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include "engine/csv_table.h"
#include "io/input_file.h"
#include "scenes/belt_landmarks.h"
#include "scenes/isomme_reader.h"
#include "scenes/text_file.h"
#include "scenes/vehicle_ranges.h"

namespace occsim::scenes {
namespace {

const Range kSpeed{0, 200, "km/h"};
const Range kPulseTime{0, 10, "s"};
const Range kCrush{0, 5, "m"};
const Range kBraking{0, 2, "g"};
const Range kSettle{0, 10, "s"};
const Range kEnergy{1e-6, 1e3, "J"};
const Range kTilt{-180, 180, "deg"};
const Range kSize{0, 100, "m"};
const Range kDeflection{0, 1, "m"};
const Range kForce{0, 1e7, "N"};
const Range kStiffness{0, 1e9, "N/m"};
const Range kDampingRamp{1e-4, 1, "m"};

void read_characteristic(TomlReader& in, const toml::table& t, const std::string& k,
                         engine::ContactCharacteristic& c) {
  c.deflection_m = in.numbers(t, k, "deflection_m", {0, 0.01}, kDeflection);
  c.force_N = in.numbers(t, k, "force_N", {0, 1000}, kForce);
  bool ok = c.deflection_m.size() == c.force_N.size() && c.deflection_m.size() >= 2 &&
            c.deflection_m[0] == 0;
  for (std::size_t i = 1; ok && i < c.deflection_m.size(); ++i)
    ok = c.deflection_m[i] > c.deflection_m[i - 1] && c.force_N[i] >= c.force_N[i - 1];
  if (!ok) {
    in.error(t.get("force_N") ? t.get("force_N") : t.get("deflection_m"), k + ".force_N",
             "the force-deflection curve is not a loading curve (allowed: deflection_m from 0, "
             "increasing, and force_N of the same length, non-decreasing, at least 2 points)");
    c.deflection_m = {0, 0.01};
    c.force_N = {0, 1000};
  }
  double steepest = 0;
  for (std::size_t i = 1; i < c.force_N.size(); ++i)
    steepest = std::max(
        steepest, (c.force_N[i] - c.force_N[i - 1]) / (c.deflection_m[i] - c.deflection_m[i - 1]));
  // Unloading is at least as steep as loading (else the unloading line would cross above the
  // loading curve); the default, 5x the steepest loading slope, returns 80 % of the work.
  c.unloading_stiffness_N_per_m =
      in.number(t, k, "unloading_stiffness_N_per_m", 5 * steepest, kStiffness);
  if (c.unloading_stiffness_N_per_m < steepest)
    in.error(t.get("unloading_stiffness_N_per_m"), k + ".unloading_stiffness_N_per_m",
             number_text(c.unloading_stiffness_N_per_m) +
                 " N/m is below the loading curve's steepest slope (allowed: " +
                 number_text(steepest) + " to 1e9 N/m)");
  c.damping_Ns_per_m = in.number(t, k, "damping_Ns_per_m", c.damping_Ns_per_m, kDamping);
  // Damping reaches its full value over the first segment of the loading curve by default.
  c.damping_ramp_m = in.number(t, k, "damping_ramp_m", c.deflection_m[1], kDampingRamp);
  c.friction_coefficient = in.number(t, k, "friction", c.friction_coefficient, kFriction);
}

// Returns a unit vector perpendicular to n (in-plane axis u of an unbounded or default surface).
Eigen::Vector3d perpendicular(const Eigen::Vector3d& n) {
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u =
      std::abs(n.dot(y)) < 0.9 ? y.cross(n) : Eigen::Vector3d::UnitX().cross(n);
  return u.normalized();
}

// Returns true if a pulse file is an ISO-MME channel file: its first line is "name :value"
// (a CSV table's is a # comment or time_s,accel_g).
bool is_isomme_channel(const std::string& text) {
  const std::size_t start = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  const std::string first = text.substr(start, text.find('\n', start) - start);
  const std::size_t colon = first.find(':');
  return colon != std::string::npos && first.rfind('#', 0) != 0 &&
         first.substr(0, colon).find(',') == std::string::npos;
}

// Returns the vehicle pulse of an ISO-MME channel file (an x acceleration, in g or m/(s*s),
// with implicit times): the samples from t = 0 on (what precedes the trigger is dropped).
// Throws std::runtime_error "FILE:LINE: key: problem".
engine::PulseSpec isomme_pulse(const std::string& text, const std::string& source) {
  const isomme::Channel c = isomme::parse_channel(text, source);
  const auto fail = [&](const std::string& key, const std::string& problem) {
    throw InputError({{source, 0, key, problem}});
  };
  const std::string code = isomme::value_of(c.header, "Channel code").value_or("");
  if (const auto parts = isomme::decode_channel_code(code);
      parts && (parts->dimension != "AC" || parts->direction != 'X'))
    fail("Channel code", "\"" + code + "\" is no x acceleration (allowed: a code with AC X in "
                         "characters 13-15, e.g. 10VEHC0000000ACXD)");
  const std::string unit = isomme::value_of(c.header, "Unit").value_or("g");
  double to_g = 1;
  if (unit == "m/(s*s)" || unit == "m/s^2" || unit == "m/s2" || unit == "m/s**2")
    to_g = 1 / engine::kStandardGravity;
  else if (unit != "g" && unit != "G")
    fail("Unit", "\"" + unit + "\" (allowed: g or m/(s*s))");
  // A channel file alone has no time channel beside it: its times are implicit.
  const std::vector<double> t = isomme::channel_times_s(c, source, {});
  engine::PulseSpec p;
  p.shape = engine::PulseShape::table;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 0) continue;
    if (std::isnan(c.samples[i]))
      fail("sample", "NOVALUE at " + std::to_string(t[i]) + " s (allowed: a pulse without "
                     "dropouts)");
    p.table_time_s.push_back(t[i]);
    p.table_accel_g.push_back(c.samples[i] * to_g);
  }
  if (p.table_time_s.size() < 2)
    fail("Number of samples", "fewer than two samples from t = 0 on (allowed: at least two)");
  return p;
}

}  // namespace

void read_pulse(TomlReader& in, const toml::table& t, const std::string& scene_file,
                PulseFileSpec& out) {
  const std::string k = "pulse";
  in.check_keys(t, k,
                {"shape", "speed_kmh", "duration_s", "crush_m", "rise_s", "fall_s", "table",
                 "scale_table_to_speed", "braking_g", "start_s"});
  engine::PulseSpec& p = out.spec;
  out.table = in.text(t, k, "table", "");
  const std::string shape = in.choice(t, k, "shape", out.table.empty() ? "none" : "table",
                                      {"none", "half_sine", "haversine", "trapezoid", "table"});
  p.shape = shape == "half_sine"   ? engine::PulseShape::half_sine
            : shape == "haversine" ? engine::PulseShape::haversine
            : shape == "trapezoid" ? engine::PulseShape::trapezoid
            : shape == "table"     ? engine::PulseShape::table
                                   : engine::PulseShape::none;
  p.speed_kmh = in.number(t, k, "speed_kmh", 0, kSpeed);
  p.duration_s = in.number(t, k, "duration_s", 0, kPulseTime);
  p.crush_m = in.number(t, k, "crush_m", 0, kCrush);
  p.rise_s = in.number(t, k, "rise_s", 0, kPulseTime);
  p.fall_s = in.number(t, k, "fall_s", 0, kPulseTime);
  p.scale_table_to_speed = in.boolean(t, k, "scale_table_to_speed", true);
  p.braking_g = in.number(t, k, "braking_g", 0, kBraking);
  p.start_s = in.number(t, k, "start_s", 0, kPulseTime);
  const toml::node* where = t.get("shape") ? t.get("shape") : t.get("table");
  const bool analytic = p.shape == engine::PulseShape::half_sine ||
                        p.shape == engine::PulseShape::haversine ||
                        p.shape == engine::PulseShape::trapezoid;
  // (A speed that is not a number is reported as such, not again as missing.)
  const bool speed_unreadable = t.get("speed_kmh") && !t.get("speed_kmh")->is_number();
  if (analytic && p.speed_kmh <= 0 && !speed_unreadable)
    in.error(t.get("speed_kmh") ? t.get("speed_kmh") : where, "pulse.speed_kmh",
             "a " + shape + " pulse needs a velocity change (allowed: above 0 to 200 km/h)");
  if (analytic && p.duration_s <= 0 && !(p.shape == engine::PulseShape::half_sine && p.crush_m > 0))
    in.error(t.get("duration_s") ? t.get("duration_s") : where, "pulse.duration_s",
             "a " + shape + " pulse needs a duration" +
                 (p.shape == engine::PulseShape::half_sine ? std::string(" or crush_m") : "") +
                 " (allowed: above 0 to 10 s)");
  if (p.shape == engine::PulseShape::half_sine && p.crush_m > 0 && p.duration_s > 0)
    in.error(t.get("duration_s"), "pulse.duration_s",
             "has no effect while crush_m sets the half-sine's duration, 2 crush_m / speed "
             "(allowed: duration_s with crush_m = 0, or crush_m alone)");
  if (p.shape == engine::PulseShape::trapezoid && p.rise_s + p.fall_s >= p.duration_s)
    in.error(t.get("rise_s") ? t.get("rise_s") : where, "pulse.rise_s",
             "rise_s + fall_s leave no plateau within duration_s (allowed: rise_s + fall_s < "
             "duration_s)");
  if (p.shape != engine::PulseShape::table && !out.table.empty())
    in.error(t.get("table"), "pulse.table",
             "\"" + out.table + "\" is given but shape is \"" + shape +
                 "\" (allowed: a table only with shape = \"table\", or no shape)");
  if (p.shape == engine::PulseShape::table) {
    if (out.table.empty()) {
      in.error(where, "pulse.table", "a table pulse needs a file (allowed: a CSV time_s,accel_g)");
      return;
    }
    const std::optional<std::string> text =
        table_file(in, t.get("table"), "pulse.table", out.table, scene_file,
                   "a CSV file time_s,accel_g or an ISO-MME channel file", out.table_path);
    if (!text) return;
    try {
      const engine::PulseSpec table = is_isomme_channel(*text)
                                          ? isomme_pulse(*text, out.table)
                                          : engine::read_pulse_table(*text, out.table);
      p.table_time_s = table.table_time_s;
      p.table_accel_g = table.table_accel_g;
    } catch (const std::runtime_error& e) {
      in.error(t.get("table"), "pulse.table", e.what());
    }
    if (p.scale_table_to_speed && p.speed_kmh <= 0)
      in.error(t.get("speed_kmh") ? t.get("speed_kmh") : t.get("table"), "pulse.speed_kmh",
               "scaling the table to a speed needs one (allowed: above 0 to 200 km/h, or "
               "scale_table_to_speed = false)");
    // A speed the table is not scaled to would change nothing: a sweep over it would run the
    // same case again and again.
    if (!p.scale_table_to_speed && p.speed_kmh > 0)
      in.error(t.get("speed_kmh"), "pulse.speed_kmh",
               "has no effect: the table keeps its own velocity change (allowed: no speed_kmh, "
               "or scale_table_to_speed = true to scale the table to it)");
  }
}

void read_t1_motion(TomlReader& in, const toml::table& t, const std::string& scene_file,
                    T1MotionFileSpec& out) {
  const std::string k = "t1_motion";
  in.check_keys(t, k, {"table"});
  out.table = in.text(t, k, "table", out.table);
  out.path = {};
  if (out.table.empty()) return;
  const std::optional<std::string> text =
      table_file(in, t.get("table"), "t1_motion.table", out.table, scene_file,
                 "a CSV file time_s,x_mm,z_mm,rot_y_deg", out.table_path);
  if (!text) return;
  try {
    // The data's frame: x forward, z up, rotation about y positive in flexion (the head
    // pitching forward, a negative rotation about SAE's y, which points right).
    const std::vector<std::vector<double>> v = engine::read_csv_table(
        *text, out.table, {{"time_s", 0}, {"x_mm", 1000}, {"z_mm", 1000}, {"rot_y_deg", 180}});
    engine::PrescribedPath& p = out.path;
    p.time_s = v[0];
    for (std::size_t i = 0; i < v[0].size(); ++i) {
      p.dx_m.push_back(1e-3 * v[1][i]);
      p.dy_m.push_back(0);
      p.dz_m.push_back(-1e-3 * v[2][i]);
      p.pitch_rad.push_back(-v[3][i] * M_PI / 180);
    }
  } catch (const std::runtime_error& e) {
    in.error(t.get("table"), "t1_motion.table", e.what());
  }
}

void read_impactor(TomlReader& in, const toml::table& t, ImpactorFileSpec& out) {
  const std::string k = "impactor";
  in.check_keys(t, k, {"enabled", "target", "axis", "mass_kg", "speed_mps", "face_diameter_m"});
  out.enabled = in.boolean(t, k, "enabled", out.enabled);
  out.target = in.choice(t, k, "target", out.target, thorax_front_landmark_names());
  out.axis_W = in.direction(t, k, "axis", out.axis_W, "the impactor's direction of travel");
  out.mass_kg = in.number(t, k, "mass_kg", out.mass_kg, {1, 200, "kg"});
  out.speed_mps = in.number(t, k, "speed_mps", out.speed_mps, {0.1, 30, "m/s"});
  out.face_diameter_m = in.number(t, k, "face_diameter_m", out.face_diameter_m, {0.01, 0.5, "m"});
}

void read_settle(TomlReader& in, const toml::table& t, SettleSpec& out) {
  in.check_keys(t, "settle", {"max_s", "energy_J"});
  out.max_s = in.number(t, "settle", "max_s", out.max_s, kSettle);
  out.energy_J = in.number(t, "settle", "energy_J", out.energy_J, kEnergy);
}

engine::ContactFace front_face(const SurfaceSpec& spec) {
  engine::ContactFace f;
  f.point_W_m = spec.point_m;
  f.normal_W = Eigen::AngleAxisd(spec.tilt_deg * M_PI / 180, Eigen::Vector3d::UnitY()) *
               spec.normal.normalized();
  f.u_W = perpendicular(f.normal_W);
  if (spec.u) f.u_W = (*spec.u - spec.u->dot(f.normal_W) * f.normal_W).normalized();
  f.half_size_m = spec.size_m / 2;
  return f;
}

engine::ContactSurface contact_surface(const SurfaceSpec& spec) {
  engine::ContactSurface s;
  s.name = spec.name;
  const engine::ContactFace front = front_face(spec);
  s.faces = spec.depth_m > 0 ? engine::box_faces(front, spec.depth_m)
                             : std::vector<engine::ContactFace>{front};
  s.characteristic = spec.characteristic;
  s.column = spec.column;
  return s;
}

SurfaceSpec surface_on_track(const Scene& scene, const SurfaceSpec& s) {
  SurfaceSpec moved = s;
  if (s.name == scene.occupant.seat_cushion || s.name == scene.occupant.seat_back)
    moved.point_m.x() += scene.occupant.seat_track_m;
  return moved;
}

void read_columns(TomlReader& in, const toml::node* node, Scene& out) {
  const toml::array* array = in.tables(node, "column");
  if (array == nullptr) return;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::table& t = *array->get(i)->as_table();
    const std::string k = "column." + std::to_string(i);
    in.check_keys(t, k, {"name", "axis", "collapse_force_N", "damping_Ns_per_m", "max_stroke_m"});
    engine::CollapsingColumn c;
    c.name = in.text(t, k, "name", "column_" + std::to_string(i + 1));
    for (const engine::CollapsingColumn& other : out.columns)
      if (other.name == c.name)
        in.error(t.get("name"), k + ".name",
                 "\"" + c.name + "\" names another column too (allowed: unique names)");
    c.axis_W = in.direction(t, k, "axis", c.axis_W, "the column's direction, forward");
    c.collapse_force_N = in.number(t, k, "collapse_force_N", c.collapse_force_N, {0, 1e5, "N"});
    c.damping_Ns_per_m = in.number(t, k, "damping_Ns_per_m", c.damping_Ns_per_m, {1, 1e7, "N s/m"});
    c.max_stroke_m = in.number(t, k, "max_stroke_m", c.max_stroke_m, {0, 0.5, "m"});
    out.columns.push_back(c);
  }
}

void read_grips(TomlReader& in, const toml::node* node, Scene& out) {
  const toml::array* array = in.tables(node, "grip");
  if (array == nullptr) return;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::table& t = *array->get(i)->as_table();
    const std::string k = "grip." + std::to_string(i);
    in.check_keys(t, k,
                  {"segment", "name", "stiffness_N_per_m", "damping_Ns_per_m", "release_force_N"});
    const std::string segment = in.text(t, k, "segment", "r_hand");
    const std::optional<body::Segment> hand = body::segment_named(segment);
    if (!hand || (*hand != body::Segment::r_hand && *hand != body::Segment::l_hand)) {
      in.error(t.get("segment"), k + ".segment",
               "\"" + segment + "\" is not a hand (allowed: r_hand, l_hand)");
      continue;
    }
    restraints::GripSpec g;
    g.name = in.text(t, k, "name", segment);
    g.stiffness_N_per_m =
        in.number(t, k, "stiffness_N_per_m", g.stiffness_N_per_m, {1, 1e7, "N/m"});
    g.damping_Ns_per_m = in.number(t, k, "damping_Ns_per_m", g.damping_Ns_per_m, {0, 1e5, "N s/m"});
    g.release_force_N = in.number(t, k, "release_force_N", g.release_force_N, {0, 1e4, "N"});
    out.grips.push_back({*hand, g});
  }
}

void read_surfaces(TomlReader& in, const toml::node* node, Scene& out) {
  const toml::array* array = in.tables(node, "surface");
  if (array == nullptr) return;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::table& t = *array->get(i)->as_table();
    const std::string k = "surface." + std::to_string(i);
    in.check_keys(t, k,
                  {"name", "point_m", "normal", "tilt_deg", "u", "size_m", "depth_m",
                   "deflection_m", "force_N", "unloading_stiffness_N_per_m", "damping_Ns_per_m",
                   "damping_ramp_m", "friction", "drawn", "column"});
    SurfaceSpec s;
    s.name = in.text(t, k, "name", "surface_" + std::to_string(i + 1));
    for (const SurfaceSpec& other : out.surfaces)
      if (other.name == s.name)
        in.error(t.get("name"), k + ".name",
                 "\"" + s.name + "\" names another surface too (allowed: unique names)");
    s.point_m = in.vector3(t, k, "point_m", s.point_m, kPosition);
    s.normal = in.vector3(t, k, "normal", s.normal, kUnitComponent);
    s.tilt_deg = in.number(t, k, "tilt_deg", 0, kTilt);
    if (s.normal.norm() < 1e-6) {
      in.error(t.get("normal"), k + ".normal", "is zero (allowed: a direction out of the surface)");
      continue;
    }
    if (t.contains("u")) {
      s.u = in.vector3(t, k, "u", Eigen::Vector3d::UnitX(), kUnitComponent);
      SurfaceSpec without_u = s;
      without_u.u.reset();
      const Eigen::Vector3d n = front_face(without_u).normal_W;
      if ((*s.u - s.u->dot(n) * n).norm() < 1e-6) {
        in.error(t.get("u"), k + ".u", "is along the normal (allowed: a direction in the plane)");
        s.u.reset();
      }
    }
    const std::vector<double> size = in.numbers(t, k, "size_m", {0, 0}, kSize);
    if (size.size() != 2)
      in.error(t.get("size_m"), k + ".size_m",
               "is not [width, height] (allowed: two sizes in m; 0 0 = unbounded)");
    else
      s.size_m = Eigen::Vector2d(size[0], size[1]);
    s.depth_m = in.number(t, k, "depth_m", s.depth_m, kSize);
    if (s.depth_m > 0 && (s.size_m.x() <= 0 || s.size_m.y() <= 0))
      in.error(t.get("depth_m"), k + ".depth_m",
               "a box needs a bounded front face (allowed: 0 for an unbounded plane, or size_m "
               "of two sizes above 0)");
    s.drawn = in.boolean(t, k, "drawn", s.drawn);
    read_characteristic(in, t, k, s.characteristic);
    if (t.contains("column")) {
      const std::string column = in.text(t, k, "column", "");
      for (std::size_t c = 0; c < out.columns.size(); ++c)
        if (out.columns[c].name == column) s.column = static_cast<int>(c);
      if (s.column < 0)
        in.error(t.get("column"), k + ".column",
                 "\"" + column + "\" is not a [[column]] of this scene (allowed: a column's name)");
    }
    out.surfaces.push_back(s);
  }
}

void read_meshes(TomlReader& in, const toml::node* node, const std::string& scene_file,
                 const std::vector<SurfaceSpec>& surfaces, std::vector<MeshSpec>& out) {
  const toml::array* array = in.tables(node, "mesh");
  if (array == nullptr) return;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::table& t = *array->get(i)->as_table();
    const std::string k = "mesh." + std::to_string(i);
    in.check_keys(t, k,
                  {"file", "on", "position_m", "rotation_deg", "scale", "colour", "hidden_from"});
    MeshSpec m;
    m.file = in.text(t, k, "file", "");
    m.file_path = in.override_of(k + ".file") ? m.file : resolve(scene_file, m.file);
    m.file_given_at = in.locate(t.get("file"), k + ".file", "");
    const std::optional<std::string> unreadable =
        m.file.empty() ? std::optional<std::string>("is not given") : io::input_file_problem(m.file_path);
    if (unreadable)
      in.error(t.get("file") ? t.get("file") : array->get(i), k + ".file",
               "\"" + m.file + "\" " + *unreadable + " (looked for " + m.file_path +
                   "; allowed: a mesh file assimp reads, such as OBJ or glTF, relative to the "
                   "scene's folder)");
    m.on = in.text(t, k, "on", m.on);
    // Surfaces are fixed in the vehicle: a mesh on one rides in the vehicle frame.
    for (const SurfaceSpec& s : surfaces)
      if (s.name == m.on) m.on = "vehicle";
    if (m.on != "vehicle" && !body::segment_named(m.on))
      in.error(t.get("on"), k + ".on",
               "\"" + m.on +
                   "\" is neither vehicle, a surface nor a segment (allowed: vehicle, a "
                   "[[surface]] name, head, upper_torso, ... l_foot)");
    m.position_m = in.vector3(t, k, "position_m", m.position_m, kPosition);
    m.rotation_rad = M_PI / 180 * in.vector3(t, k, "rotation_deg", Eigen::Vector3d::Zero(), kTilt);
    m.scale = in.number(t, k, "scale", m.scale, {1e-6, 1e6, "m per file unit"});
    m.colour = in.vector3(t, k, "colour", m.colour, {0, 1, "(linear RGB)"});
    m.hidden_from = in.strings(t, k, "hidden_from", {});
    for (const std::string& c : m.hidden_from) {
      if (std::find(kCameraPresets.begin(), kCameraPresets.end(), c) != kCameraPresets.end())
        continue;
      std::string cameras;
      for (std::string_view p : kCameraPresets)
        cameras += (cameras.empty() ? "" : ", ") + std::string(p);
      in.error(t.get("hidden_from"), k + ".hidden_from",
               "\"" + c + "\" is not a camera (allowed: " + cameras + ")");
    }
    out.push_back(m);
  }
}

}  // namespace occsim::scenes
