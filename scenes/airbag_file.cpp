#include "scenes/airbag_file.h"

#include <cmath>

#include "scenes/vehicle_ranges.h"

namespace occsim::scenes {
namespace {

const Range kSemiAxis{0.02, 1.5, "m"};
const Range kFraction{0.01, 1, "(fraction of the full lateral size)"};
const Range kUnfoldTime{1e-3, 0.5, "s"};
const Range kTableTime{0, 1, "s after firing"};
const Range kMassFlow{0, 100, "kg/s"};
const Range kTemperature{100, 3000, "K"};
const Range kArea{0, 0.5, "m^2"};
const Range kDischarge{0.05, 1, "(discharge coefficient)"};
const Range kHeatCapacity{100, 20000, "J/(kg K)"};
const Range kPressure{1e3, 1e6, "Pa"};
const Range kFoldedVolume{1e-5, 0.01, "m^3"};

// The defaults of one kind of bag: full semi-axes (m), firing and unfolding (s), a triangular
// inflator mass-flow history carrying gas_kg, peaking at peak_s and ending at end_s, and vents.
struct KindDefaults {
  const char* kind;
  double depth_m, width_m, height_m;
  double fire_s, unfold_s;
  double gas_kg, peak_s, end_s;
  int vents;
  double vent_diameter_m;
};

// Sizes and times: the note's typical figures (driver 60-80 L deploying in 20-30 ms, passenger
// 100-120 L in 30-40 ms); docs/airbags.md gives the inflators' and vents' reasoning.
constexpr KindDefaults kKinds[] = {
    // 120 L, from the panel's top rearward toward the head and chest
    {"passenger", 0.33, 0.3, 0.29, 0.015, 0.035, 0.12, 0.01, 0.04, 2, 0.045},
    // 64 L, from the wheel's hub toward the chest and face
    {"driver", 0.17, 0.3, 0.3, 0.015, 0.025, 0.05, 0.005, 0.03, 2, 0.03},
    // 17 L, from the lower panel over the knees
    {"knee", 0.08, 0.25, 0.2, 0.012, 0.02, 0.015, 0.004, 0.02, 1, 0.02},
};

// The inflator's gas temperature (K): a hybrid inflator's tank-test figure; the bag's walls are
// adiabatic here, so a lower figure than a pyrotechnic one stands in for the heat the fabric takes.
constexpr double kInflatorTemperatureK = 600;

// Reads the inflator table: three arrays of one length, times strictly increasing.
void read_inflator(TomlReader& in, const toml::table& t, const std::string& k,
                   restraints::AirbagGasSpec& g) {
  const bool any = t.contains("inflator_time_s") || t.contains("inflator_mass_flow_kg_per_s") ||
                   t.contains("inflator_temperature_K");
  if (!any) return;
  const std::vector<double> ts = in.numbers(t, k, "inflator_time_s", {}, kTableTime);
  const std::vector<double> m = in.numbers(t, k, "inflator_mass_flow_kg_per_s", {}, kMassFlow);
  const std::vector<double> T = in.numbers(t, k, "inflator_temperature_K", {}, kTemperature);
  const toml::node* at =
      t.get("inflator_time_s") ? t.get("inflator_time_s") : t.get("inflator_mass_flow_kg_per_s");
  if (ts.size() < 2 || m.size() != ts.size() || T.size() != ts.size()) {
    in.error(at, k + ".inflator_time_s",
             std::to_string(ts.size()) + " times, " + std::to_string(m.size()) + " mass flows, " +
                 std::to_string(T.size()) +
                 " temperatures (allowed: two or more points, one of each per time)");
    return;
  }
  for (std::size_t i = 1; i < ts.size(); ++i)
    if (ts[i] <= ts[i - 1])
      in.error(t.get("inflator_time_s"), k + ".inflator_time_s",
               "value " + std::to_string(i + 1) + " = " + number_text(ts[i]) +
                   " does not increase (allowed: strictly increasing times)");
  g.inflator_time_s = ts;
  g.inflator_mass_flow_kg_per_s = m;
  g.inflator_temperature_K = T;
}

}  // namespace

restraints::AirbagSpec default_airbag(const std::string& kind) {
  const KindDefaults* d = &kKinds[0];
  for (const KindDefaults& k : kKinds)
    if (kind == k.kind) d = &k;
  restraints::AirbagSpec b;
  b.name = d->kind;
  b.kind = d->kind;
  restraints::AirbagShapeSpec& s = b.shape;
  s.depth_semi_axis_m = d->depth_m;
  s.width_semi_axis_m = d->width_m;
  s.height_semi_axis_m = d->height_m;
  s.fire_s = d->fire_s;
  s.unfold_s = d->unfold_s;
  restraints::AirbagGasSpec& g = b.gas;
  g.inflator_time_s = {0, d->peak_s, d->end_s};
  g.inflator_mass_flow_kg_per_s = {0, 2 * d->gas_kg / d->end_s, 0};
  g.inflator_temperature_K = {kInflatorTemperatureK, kInflatorTemperatureK, kInflatorTemperatureK};
  g.vent_area_m2 = d->vents * M_PI * d->vent_diameter_m * d->vent_diameter_m / 4;
  g.vent_discharge_coefficient = 0.7;  // the note: 0.6-0.8
  g.leak_area_m2 = 0;                  // coated fabric
  return b;
}

void read_airbags(TomlReader& in, const toml::node* node,
                  std::vector<restraints::AirbagSpec>& out) {
  const toml::array* array = in.tables(node, "airbag");
  if (array == nullptr) return;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::table& t = *array->get(i)->as_table();
    const std::string k = "airbag." + std::to_string(i);
    in.check_keys(t, k,
                  {"name",
                   "kind",
                   "module_m",
                   "deploy",
                   "up",
                   "semi_axes_m",
                   "folded_lateral_fraction",
                   "fire_s",
                   "unfold_s",
                   "inflator_time_s",
                   "inflator_mass_flow_kg_per_s",
                   "inflator_temperature_K",
                   "vent_area_m2",
                   "vent_discharge_coefficient",
                   "leak_area_m2",
                   "cp_J_per_kg_K",
                   "cv_J_per_kg_K",
                   "ambient_pressure_Pa",
                   "ambient_temperature_K",
                   "folded_volume_m3"});
    const std::string kind = in.choice(t, k, "kind", "passenger", {"passenger", "driver", "knee"});
    restraints::AirbagSpec b = default_airbag(kind);
    b.name = in.text(t, k, "name", kind);
    restraints::AirbagShapeSpec& s = b.shape;
    s.module_W_m = in.vector3(t, k, "module_m", s.module_W_m, kPosition);
    s.deploy_W = in.direction(t, k, "deploy", s.deploy_W, "the direction the bag unfolds");
    const Eigen::Vector3d up = in.direction(t, k, "up", s.up_W, "the bag's up direction");
    const Eigen::Vector3d normal_up = up - up.dot(s.deploy_W) * s.deploy_W;
    if (normal_up.norm() < 0.1)
      in.error(t.get("up") ? t.get("up") : t.get("deploy"), k + ".up",
               "lies along deploy (allowed: a direction at least 6 degrees off deploy)");
    else
      s.up_W = normal_up.normalized();
    const Eigen::Vector3d axes =
        in.vector3(t, k, "semi_axes_m",
                   {s.depth_semi_axis_m, s.width_semi_axis_m, s.height_semi_axis_m}, kSemiAxis);
    s.depth_semi_axis_m = axes.x();
    s.width_semi_axis_m = axes.y();
    s.height_semi_axis_m = axes.z();
    s.folded_lateral_fraction =
        in.number(t, k, "folded_lateral_fraction", s.folded_lateral_fraction, kFraction);
    s.fire_s = in.number(t, k, "fire_s", s.fire_s, kFireTime);
    s.unfold_s = in.number(t, k, "unfold_s", s.unfold_s, kUnfoldTime);
    restraints::AirbagGasSpec& g = b.gas;
    read_inflator(in, t, k, g);
    g.vent_area_m2 = in.number(t, k, "vent_area_m2", g.vent_area_m2, kArea);
    g.vent_discharge_coefficient =
        in.number(t, k, "vent_discharge_coefficient", g.vent_discharge_coefficient, kDischarge);
    g.leak_area_m2 = in.number(t, k, "leak_area_m2", g.leak_area_m2, kArea);
    g.gas.cp_J_per_kg_K = in.number(t, k, "cp_J_per_kg_K", g.gas.cp_J_per_kg_K, kHeatCapacity);
    g.gas.cv_J_per_kg_K = in.number(t, k, "cv_J_per_kg_K", g.gas.cv_J_per_kg_K, kHeatCapacity);
    if (g.gas.cv_J_per_kg_K >= g.gas.cp_J_per_kg_K)
      in.error(t.get("cv_J_per_kg_K") ? t.get("cv_J_per_kg_K") : t.get("cp_J_per_kg_K"),
               k + ".cv_J_per_kg_K",
               number_text(g.gas.cv_J_per_kg_K) + " is not below cp " +
                   number_text(g.gas.cp_J_per_kg_K) + " (allowed: cv < cp, an ideal gas)");
    g.ambient_pressure_Pa =
        in.number(t, k, "ambient_pressure_Pa", g.ambient_pressure_Pa, kPressure);
    g.ambient_temperature_K =
        in.number(t, k, "ambient_temperature_K", g.ambient_temperature_K, kTemperature);
    g.initial_volume_m3 = in.number(t, k, "folded_volume_m3", g.initial_volume_m3, kFoldedVolume);
    for (const restraints::AirbagSpec& other : out)
      if (other.name == b.name)
        in.error(t.get("name") ? t.get("name") : t.get("kind"), k + ".name",
                 "\"" + b.name + "\" names another airbag too (allowed: one name per bag)");
    out.push_back(std::move(b));
  }
}

}  // namespace occsim::scenes
