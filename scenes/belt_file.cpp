#include "scenes/belt_file.h"

#include <algorithm>
#include <limits>

#include "scenes/belt_landmarks.h"
#include "scenes/vehicle_ranges.h"

namespace occsim::scenes {
namespace {

const Range kStrain{1e-4, 1, "(unit strain)"};
const Range kStrainStiffness{1, 1e7, "N per unit strain"};
const Range kSlack{0, 1, "m"};
const Range kPullIn{0, 0.5, "m"};
const Range kPayout{0, 2, "m"};
const Range kBeltForce{0, 1e5, "N"};
const Range kRampTime{1e-4, 1, "s"};
const Range kDecel{0.05, 10, "g"};
const Range kTravel{0, 0.5, "m"};
const Range kTissueDeflection{1e-4, 0.3, "m"};
const Range kTissueForce{1, 1e5, "N"};
const Range kUnloadingRatio{1, 100, "(unloading slope over loading secant)"};

// Default friction (static, dynamic) of webbing over a vehicle ring and over the body: one
// coefficient each, the sliding webbing's (docs/restraints.md: D-ring and buckle 0.1-0.3,
// polished rings at the low end; body about 0.8 at the start of a slide, 0.6 sliding). The
// webbing is massless: a static coefficient above the dynamic one would make it slip from one
// balance to the other within a step (in frontal_belted 150-420 N tension steps), where real
// webbing's mass and the clothing's give spread the slip over milliseconds.
constexpr double kRingFrictionStatic = 0.1, kRingFrictionDynamic = 0.1;
constexpr double kBodyFrictionStatic = 0.6, kBodyFrictionDynamic = 0.6;

std::vector<std::string> default_span_names(const std::string& belt, std::size_t spans) {
  if (belt == "shoulder" && spans == 3)
    return {"shoulder_upper", "shoulder_chest", "shoulder_lower"};
  if (belt == "lap" && spans == 3) return {"lap_outboard", "lap_front", "lap_inboard"};
  std::vector<std::string> names;
  for (std::size_t i = 0; i < spans; ++i) names.push_back(belt + "_" + std::to_string(i + 1));
  return names;
}

// Reads a table of points as two arrays x_key and y_key of one length (at least one point),
// x strictly increasing, y not decreasing; leaves x and y as they are when both are absent.
void read_curve(TomlReader& in, const toml::table& t, const std::string& k, std::string_view x_key,
                std::string_view y_key, const Range& rx, const Range& ry, std::vector<double>& x,
                std::vector<double>& y) {
  if (!t.contains(x_key) && !t.contains(y_key)) return;
  const std::vector<double> xs = in.numbers(t, k, x_key, {}, rx);
  const std::vector<double> ys = in.numbers(t, k, y_key, {}, ry);
  const std::string key = k + "." + std::string(x_key);
  if (xs.empty() || xs.size() != ys.size()) {
    in.error(t.get(x_key) ? t.get(x_key) : t.get(y_key), key,
             std::to_string(xs.size()) + " values against " + std::to_string(ys.size()) + " in " +
                 std::string(y_key) + " (allowed: one or more points, one value of each)");
    return;
  }
  for (std::size_t i = 1; i < xs.size(); ++i) {
    if (xs[i] <= xs[i - 1])
      in.error(t.get(x_key), key,
               "value " + std::to_string(i + 1) + " = " + number_text(xs[i]) +
                   " does not increase (allowed: strictly increasing values)");
    if (ys[i] < ys[i - 1])
      in.error(t.get(y_key), k + "." + std::string(y_key),
               "value " + std::to_string(i + 1) + " = " + number_text(ys[i]) +
                   " decreases (allowed: values that do not decrease)");
  }
  x = xs;
  y = ys;
}

BeltRoutePoint read_route_point(TomlReader& in, const toml::table& p, const std::string& pk,
                                const toml::node* where) {
  in.check_keys(p, pk,
                {"ring", "segment", "at", "point_m", "slides", "rides", "friction_static",
                 "friction_dynamic"});
  BeltRoutePoint bp;
  bp.ring = in.text(p, pk, "ring", "");
  bp.landmark = in.text(p, pk, "at", "");
  bp.point_m = in.vector3(p, pk, "point_m", Eigen::Vector3d::Zero(), kPosition);
  const bool ring = p.contains("ring");
  bp.slides = in.boolean(p, pk, "slides", true);
  bp.rides = in.boolean(p, pk, "rides", true);
  bp.friction_static = in.number(p, pk, "friction_static",
                                 ring ? kRingFrictionStatic : kBodyFrictionStatic, kFriction);
  bp.friction_dynamic = in.number(p, pk, "friction_dynamic",
                                  ring ? kRingFrictionDynamic : kBodyFrictionDynamic, kFriction);
  if (bp.friction_dynamic > bp.friction_static)
    in.error(p.get("friction_dynamic"), pk + ".friction_dynamic",
             number_text(bp.friction_dynamic) + " exceeds friction_static = " +
                 number_text(bp.friction_static) + " (allowed: 0 to friction_static)");
  if (ring) {
    const bool word = !bp.ring.empty() && std::all_of(bp.ring.begin(), bp.ring.end(), [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    });
    if (!word)
      in.error(p.get("ring"), pk + ".ring",
               "\"" + bp.ring + "\" is not a ring name (allowed: lower-case letters, digits, _)");
    if (p.contains("at") || p.contains("segment"))
      in.error(where, pk,
               "is a ring and a body point (allowed: ring with point_m in W, or a body "
               "point: at, or segment with point_m)");
    if (!p.contains("point_m"))
      in.error(
          where, pk + ".point_m",
          "is missing for ring \"" + bp.ring + "\" (allowed: [x, y, z] in the vehicle frame, m)");
    return bp;
  }
  const std::string segment = in.text(p, pk, "segment", "");
  const std::optional<body::Segment> seg = body::segment_named(segment);
  if (bp.landmark.empty() && !seg) {
    in.error(p.get("segment") ? p.get("segment") : where, pk + ".segment",
             "\"" + segment +
                 "\" is not a segment (allowed: a segment name such as upper_torso, with point_m "
                 "in its frame; at = a landmark; or ring = a name, with point_m in W)");
    return bp;
  }
  if (seg) bp.segment = *seg;
  const std::vector<std::string>& names = belt_landmark_names();
  if (!bp.landmark.empty() && std::find(names.begin(), names.end(), bp.landmark) == names.end()) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    in.error(p.get("at"), pk + ".at",
             "\"" + bp.landmark + "\" is not a belt landmark (allowed: " + list + ")");
  }
  if (bp.landmark.empty() && !p.contains("point_m"))
    in.error(where, pk, "has neither at nor point_m (allowed: one of them)");
  return bp;
}

void read_retractor(TomlReader& in, const toml::table& t, const std::string& k,
                    restraints::RetractorSpec& r) {
  in.check_keys(t, k,
                {"enabled", "lock", "lock_s", "lock_decel_g", "lock_travel_m", "film_spool_m",
                 "film_spool_force_N"});
  r.enabled = in.boolean(t, k, "enabled", true);
  const std::string lock = in.choice(t, k, "lock", "vehicle", {"vehicle", "time"});
  r.lock = lock == "time" ? restraints::LockSensor::time : restraints::LockSensor::vehicle;
  r.lock_s = in.number(t, k, "lock_s", r.lock_s, kFireTime);
  r.lock_decel_g = in.number(t, k, "lock_decel_g", r.lock_decel_g, kDecel);
  r.lock_travel_m = in.number(t, k, "lock_travel_m", r.lock_travel_m, kTravel);
  r.film_spool_m = in.number(t, k, "film_spool_m", 0.015, kTravel);
  r.film_spool_force_N = in.number(t, k, "film_spool_force_N", r.film_spool_force_N, kTissueForce);
}

void read_limiter(TomlReader& in, const toml::table& t, const std::string& k,
                  restraints::LoadLimiter& l) {
  in.check_keys(
      t, k, {"enabled", "force_N", "payout_m", "payout_force_N", "switch_s", "switched_force_N"});
  l.enabled = in.boolean(t, k, "enabled", l.enabled);
  if (t.contains("force_N")) {
    l.payout_m = {0};
    l.force_N = {in.number(t, k, "force_N", l.force_N.front(), kBeltForce)};
    if (t.contains("payout_m") || t.contains("payout_force_N"))
      in.error(t.get("force_N"), k + ".force_N",
               "given with a force-payout table (allowed: force_N for a constant limiter, or "
               "payout_m with payout_force_N)");
  }
  read_curve(in, t, k, "payout_m", "payout_force_N", kPayout, kBeltForce, l.payout_m, l.force_N);
  if (t.contains("switch_s") != t.contains("switched_force_N"))
    in.error(t.get("switch_s") ? t.get("switch_s") : t.get("switched_force_N"),
             k + (t.contains("switch_s") ? ".switch_s" : ".switched_force_N"),
             "given alone (allowed: switch_s with switched_force_N, a two-stage limiter)");
  l.switch_s = in.number(t, k, "switch_s", l.switch_s, kFireTime);
  l.switched_force_N = in.number(t, k, "switched_force_N", l.switched_force_N, kBeltForce);
}

void read_buckle_pretensioner(TomlReader& in, const toml::table& t, const std::string& k,
                              BeltFileSpec& b) {
  in.check_keys(
      t, k, {"enabled", "ring", "direction", "fire_s", "pull_in_m", "duration_s", "force_cap_N"});
  restraints::BucklePretensioner& p = b.spec.buckle_pretensioner;
  p.enabled = in.boolean(t, k, "enabled", p.enabled);
  b.buckle_pretensioner_ring = in.text(t, k, "ring", "buckle");
  p.direction_W = in.direction(t, k, "direction", p.direction_W, "any direction in W");
  p.fire_s = in.number(t, k, "fire_s", p.fire_s, kFireTime);
  p.pull_in_m = in.number(t, k, "pull_in_m", p.pull_in_m, kPullIn);
  p.duration_s = in.number(t, k, "duration_s", p.duration_s, kRampTime);
  p.force_cap_N = in.number(t, k, "force_cap_N", p.force_cap_N, kBeltForce);
  if (!p.enabled) return;
  for (const BeltRoutePoint& r : b.through)
    if (r.ring == b.buckle_pretensioner_ring) return;
  in.error(t.get("ring") ? t.get("ring") : t.get("enabled"), k + ".ring",
           "\"" + b.buckle_pretensioner_ring +
               "\" is not a ring of this belt (allowed: the name of one of its through rings)");
}

}  // namespace

std::string route_point_name(const BeltRoutePoint& p, std::size_t index) {
  if (!p.ring.empty()) return p.ring;
  if (!p.landmark.empty()) return p.landmark;
  return std::string(body::name_of(p.segment)) + "_" + std::to_string(index + 1);
}

void read_belts(TomlReader& in, const toml::node* node, std::vector<BeltFileSpec>& out) {
  const toml::array* array = in.tables(node, "belt");
  if (array == nullptr) return;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::table& t = *array->get(i)->as_table();
    const std::string k = "belt." + std::to_string(i);
    in.check_keys(t, k,
                  {"name", "from_m", "to_m", "through", "spans", "webbing_strain",
                   "webbing_force_N", "stiffness_N_per_strain", "damping_Ns_per_m", "slack_m",
                   "retractor", "pretensioner", "buckle_pretensioner", "load_limiter"});
    BeltFileSpec b;
    b.name = in.text(t, k, "name", "belt_" + std::to_string(i + 1));
    b.spec.name = b.name;
    b.from_W_m = in.vector3(t, k, "from_m", Eigen::Vector3d::Zero(), kPosition);
    b.to_W_m = in.vector3(t, k, "to_m", Eigen::Vector3d::Zero(), kPosition);
    const toml::node* through = t.get("through");
    const toml::array* points = through ? through->as_array() : nullptr;
    if (points == nullptr || points->empty() || !points->is_array_of_tables()) {
      in.error(through, k + ".through",
               "names no point (allowed: [{ ring = \"d_ring\", point_m = [x, y, z] }, { at = "
               "\"right_shoulder\" }, { segment = \"upper_torso\", point_m = [x, y, z] }, ...])");
      continue;
    }
    bool on_body = false;
    for (std::size_t j = 0; j < points->size(); ++j) {
      b.through.push_back(read_route_point(in, *points->get(j)->as_table(),
                                           k + ".through." + std::to_string(j), points->get(j)));
      on_body = on_body || b.through.back().ring.empty();
    }
    if (!on_body)
      in.error(through, k + ".through",
               "runs through rings only (allowed: at least one body point)");
    const std::size_t spans = b.through.size() + 1;
    b.spec.span_names = in.strings(t, k, "spans", default_span_names(b.name, spans));
    if (b.spec.span_names.size() != spans)
      in.error(t.get("spans"), k + ".spans",
               "names " + std::to_string(b.spec.span_names.size()) + " spans of " +
                   std::to_string(spans) + " (allowed: one name per span)");
    restraints::WebbingMaterial& m = b.spec.material;
    if (t.contains("stiffness_N_per_strain")) {
      m.strain = {1};
      m.force_N = {in.number(t, k, "stiffness_N_per_strain", 1e5, kStrainStiffness)};
      if (t.contains("webbing_strain") || t.contains("webbing_force_N"))
        in.error(t.get("stiffness_N_per_strain"), k + ".stiffness_N_per_strain",
                 "given with a force-strain table (allowed: one of stiffness_N_per_strain or "
                 "webbing_strain with webbing_force_N)");
    }
    read_curve(in, t, k, "webbing_strain", "webbing_force_N", kStrain, kBeltForce, m.strain,
               m.force_N);
    if (m.force_N.front() <= 0)
      in.error(t.get("webbing_force_N"), k + ".webbing_force_N",
               "starts at 0 N (allowed: a force above 0 at the first strain)");
    b.spec.damping_Ns_per_m =
        in.number(t, k, "damping_Ns_per_m", b.spec.damping_Ns_per_m, kDamping);
    b.spec.slack_m = in.number(t, k, "slack_m", b.spec.slack_m, kSlack);
    read_retractor(in, in.table(t, k, "retractor"), k + ".retractor", b.spec.retractor);
    const toml::table& pt = in.table(t, k, "pretensioner");
    const std::string ptk = k + ".pretensioner";
    in.check_keys(pt, ptk, {"enabled", "fire_s", "pull_in_m", "duration_s", "force_cap_N"});
    restraints::Pretensioner& pre = b.spec.pretensioner;
    pre.enabled = in.boolean(pt, ptk, "enabled", pre.enabled);
    pre.fire_s = in.number(pt, ptk, "fire_s", pre.fire_s, kFireTime);
    pre.pull_in_m = in.number(pt, ptk, "pull_in_m", pre.pull_in_m, kPullIn);
    pre.duration_s = in.number(pt, ptk, "duration_s", pre.duration_s, kRampTime);
    pre.force_cap_N = in.number(pt, ptk, "force_cap_N", pre.force_cap_N, kBeltForce);
    read_limiter(in, in.table(t, k, "load_limiter"), k + ".load_limiter", b.spec.load_limiter);
    read_buckle_pretensioner(in, in.table(t, k, "buckle_pretensioner"), k + ".buckle_pretensioner",
                             b);
    const toml::node* retractor = t.get("retractor");
    const toml::node* enabled =
        retractor && retractor->as_table() ? retractor->as_table()->get("enabled") : retractor;
    if ((pre.enabled || b.spec.load_limiter.enabled) && !b.spec.retractor.enabled)
      in.error(enabled, k + ".retractor.enabled",
               "false (no retractor) but a pretensioner or load limiter is enabled (allowed: true, "
               "a retractor at from_m holding them)");
    // Slack is loose webbing at t = 0: an unlocked spool reels it in at once, so a retractor
    // must be locked from t = 0 to keep it (as sled tests lock it).
    const restraints::RetractorSpec& r = b.spec.retractor;
    if (b.spec.slack_m > 0 && r.enabled &&
        !(r.lock == restraints::LockSensor::time && r.lock_s <= 0))
      in.error(t.get("slack_m"), k + ".slack_m",
               number_text(b.spec.slack_m) +
                   " m of slack that the retractor reels in before it locks (allowed: 0, or "
                   "a retractor locked from t = 0: lock = \"time\", lock_s = 0)");
    out.push_back(b);
  }
}

void read_tissue(TomlReader& in, const toml::table& t, const std::string& k,
                 restraints::SoftTissueSpec& out) {
  in.check_keys(t, k,
                {"enabled", "deflection_m", "force_N", "unloading_ratio", "damping_Ns_per_m"});
  out.enabled = in.boolean(t, k, "enabled", out.enabled);
  read_curve(in, t, k, "deflection_m", "force_N", kTissueDeflection, kTissueForce, out.deflection_m,
             out.force_N);
  out.unloading_ratio = in.number(t, k, "unloading_ratio", out.unloading_ratio, kUnloadingRatio);
  out.damping_Ns_per_m = in.number(t, k, "damping_Ns_per_m", out.damping_Ns_per_m, kDamping);
}

}  // namespace occsim::scenes
