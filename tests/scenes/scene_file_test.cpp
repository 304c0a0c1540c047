// Scene files: defaults, the resolved scene, overrides.
#include <doctest/doctest.h>

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/joint_angles.h"
#include "scenes/scene_file.h"
#include "scenes/scene_writer.h"
#include "tests/test_support.h"

namespace occsim {
namespace {

const char* const kShippedScenes[] = {"scenes/spacewalk_yaw.toml", "scenes/spacewalk_pitch.toml",
                                      "scenes/spacewalk_roll.toml", "scenes/swim_vkick.toml",
                                      "scenes/swim_flutter.toml"};

TEST_CASE("an empty scene is valid: every key has a default") {
  const scenes::Scene s = scenes::parse_scene("", "empty.toml", {});
  CHECK(s.name == "empty");
  CHECK(s.occupant.subject == "p50");
  CHECK(s.sim.time_step_s == 1e-4);
  CHECK(s.sim.gravity_mps2.z() == doctest::Approx(9.80665));
  CHECK(s.motion.phases.empty());
  CHECK_FALSE(s.drag.enabled);
}

TEST_CASE("every built-in subject takes the default joints at the crash scenes' time step") {
  // The stops' stiffest parts and their tissue damping are checked against the lighter segment's
  // inertia about each axis (the p5's are the smallest): the defaults must pass for every subject.
  for (const char* subject : {"p5", "p25", "p50", "p75", "p95"}) {
    CAPTURE(subject);
    CHECK_NOTHROW(scenes::parse_scene("[sim]\ntime_step_s = 1e-4\n", "s.toml",
                                      {std::string("occupant.subject=") + subject}));
  }
}

TEST_CASE(
    "occupant.joint_scaling = mass scales the defaults to the body's mass, not a scene's own "
    "values, and every built-in subject takes them") {
  const auto joint = [](const scenes::Scene& s, body::Joint j) -> const engine::JointResistance& {
    return s.joints[body::index_of(j)];
  };
  const engine::JointResistance& lumbar =
      scenes::default_joint_resistance()[body::index_of(body::Joint::lumbar)];
  const engine::JointResistance& neck =
      scenes::default_joint_resistance()[body::index_of(body::Joint::neck)];
  // The p50's own defaults are exactly what it takes: its mass is the reference.
  const scenes::Scene p50 = scenes::parse_scene("", "s.toml", {"occupant.joint_scaling=mass"});
  CHECK(p50.joint_resistance_mass_ratio == 1);
  CHECK(joint(p50, body::Joint::lumbar).axes[0].stiffness_Nm_per_rad ==
        lumbar.axes[0].stiffness_Nm_per_rad);
  const scenes::Scene unscaled =
      scenes::parse_scene("", "s.toml", {"occupant.subject=p95", "occupant.joint_scaling=none"});
  CHECK(unscaled.joint_resistance_mass_ratio == 1);
  CHECK(joint(unscaled, body::Joint::lumbar).axes[0].stiffness_Nm_per_rad ==
        lumbar.axes[0].stiffness_Nm_per_rad);
  const scenes::Scene p95 =
      scenes::parse_scene("[joints.neck]\ndamping_Nms_per_rad = 2.5\n", "s.toml",
                          {"occupant.subject=p95", "occupant.joint_scaling=mass"});
  const double m = p95.joint_resistance_mass_ratio;
  // The built-in p95 against the p50: 91.1 against 73.4 kg.
  CHECK(m == doctest::Approx(91.08 / 73.44).epsilon(1e-3));
  // The default scales so.
  CHECK(scenes::parse_scene("", "s.toml", {"occupant.subject=p95"}).joint_resistance_mass_ratio ==
        m);
  CHECK(joint(p95, body::Joint::lumbar).axes[0].stiffness_Nm_per_rad ==
        doctest::Approx(m * lumbar.axes[0].stiffness_Nm_per_rad));
  CHECK(joint(p95, body::Joint::lumbar).damping_Nms_per_rad ==
        doctest::Approx(std::pow(m, 4.0 / 3.0) * lumbar.damping_Nms_per_rad));
  CHECK(joint(p95, body::Joint::neck).axes[0].stop[1].moment_Nm ==
        doctest::Approx(m * neck.axes[0].stop[1].moment_Nm));
  CHECK(joint(p95, body::Joint::neck).axes[0].max_rad == neck.axes[0].max_rad);
  CHECK(joint(p95, body::Joint::neck).damping_Nms_per_rad == 2.5);  // the scene's, as given
  // Its resolved scene reads back to the same joints (the scene's values and the scale's).
  const scenes::Scene again =
      scenes::parse_scene(scenes::resolved_scene_toml(p95), "resolved.toml", {});
  for (body::Joint j : body::joints_of(body::ModelKind::hanavan15)) {
    CAPTURE(body::name_of(j));
    CHECK(joint(again, j).axes[0].stiffness_Nm_per_rad ==
          joint(p95, j).axes[0].stiffness_Nm_per_rad);
    CHECK(joint(again, j).damping_Nms_per_rad == joint(p95, j).damping_Nms_per_rad);
  }
  // Scaled, the smallest bodies' stops and damping still pass the checks of the time step.
  for (const char* subject : {"p5", "p25", "p75", "p95"}) {
    CAPTURE(subject);
    CHECK_NOTHROW(scenes::parse_scene(
        "[sim]\ntime_step_s = 1e-4\n", "s.toml",
        {std::string("occupant.subject=") + subject, "occupant.joint_scaling=mass"}));
  }
  for (const char* subject : {"m5", "m50", "m95", "f5", "f50", "f95"}) {
    CAPTURE(subject);
    CHECK_NOTHROW(
        scenes::parse_scene("[sim]\ntime_step_s = 1e-4\n", "s.toml",
                            {"occupant.model=huston17", std::string("occupant.subject=") + subject,
                             "occupant.joint_scaling=mass"}));
  }
}

TEST_CASE("the default joint resistance gives every joint a range, stiffness, stops and damping") {
  for (const body::ModelKind model : {body::ModelKind::hanavan15, body::ModelKind::huston17})
    for (body::Joint j : body::joints_of(model)) {
      CAPTURE(body::name_of(model));
      CAPTURE(body::name_of(j));
      const engine::JointResistance& r = scenes::default_joint_resistance(model)[body::index_of(j)];
      CHECK(r.damping_Nms_per_rad > 0);
      CHECK(r.stop_damping_time_s > 0);
      CHECK(r.stop_max_moment_Nm > 0);
      for (const engine::AxisResistance& a : r.axes) {
        for (const engine::StopEnd& end : a.stop) {
          CHECK(end.moment_Nm > 0);
          CHECK(end.growth_rad > 0);
        }
        CHECK(a.min_rad < a.max_rad);
        CHECK(a.min_rad <= a.neutral_rad);
        CHECK(a.neutral_rad <= a.max_rad);
        CHECK(a.stiffness_Nm_per_rad > 0);
      }
    }
  // Knees and elbows do not hyperextend.
  for (body::Joint j : {body::Joint::r_knee, body::Joint::l_elbow})
    CHECK(scenes::default_joint_resistance()[body::index_of(j)].axes[0].min_rad == 0);
}

TEST_CASE("a joint's slide is read along the parent's axes, scaled with the body, and checked") {
  const std::string neck =
      "[joints.neck]\nslide_stiffness_N_per_m = [0, 0, 30000]\n"
      "slide_damping_Ns_per_m = [0, 0, 400]\n";
  const scenes::Scene p50 = scenes::parse_scene(neck, "s.toml", {});
  const engine::JointResistance& r = p50.joints[body::index_of(body::Joint::neck)];
  CHECK(r.slide_stiffness_N_per_m == Eigen::Vector3d(0, 0, 30000));
  CHECK(r.slide_damping_Ns_per_m == Eigen::Vector3d(0, 0, 400));
  // The defaults slide nowhere.
  for (const engine::JointResistance& d : scenes::default_joint_resistance())
    CHECK(d.slide_stiffness_N_per_m.isZero());
  // Equal-stress, equal-velocity similarity scales a default slide (N/m by L, N s/m by L^2), as
  // the other joint values (only the defaults: a scene's values are taken as given).
  std::array<engine::JointResistance, body::kJointCount> defaults =
      scenes::default_joint_resistance();
  engine::JointResistance& d = defaults[body::index_of(body::Joint::neck)];
  d.slide_stiffness_N_per_m = {0, 0, 30000};
  d.slide_damping_Ns_per_m = {0, 0, 400};
  const engine::JointResistance scaled = engine::scaled_joint_resistance(d, 8.0);
  CHECK(scaled.slide_stiffness_N_per_m.z() == doctest::Approx(2 * 30000));
  CHECK(scaled.slide_damping_Ns_per_m.z() == doctest::Approx(4 * 400));
  const std::pair<std::string, std::string> bad[] = {
      {"slide_stiffness_N_per_m = [0, 30000]",
       "joints.neck.slide_stiffness_N_per_m: is not [x, y, z]"},
      // k dt^2 / m <= 1 with the head's 5.8 kg at 1e-4 s: at most 5.8e8 N/m, beyond the range
      // of the key; at 1e-3 s, 5.8e6.
      {"slide_stiffness_N_per_m = [0, 0, 1e7]\n[sim]\ntime_step_s = 1e-3",
       "joints.neck.slide_stiffness_N_per_m: 1e+07 N/m makes explicit integration of the slide "
       "unstable at sim.time_step_s = 0.001 s"},
      {"slide_damping_Ns_per_m = [0, 0, 9000]\n[sim]\ntime_step_s = 1e-3",
       "joints.neck.slide_damping_Ns_per_m: 9000 N s/m makes explicit integration of the slide "
       "unstable"}};
  for (const auto& [table, expected_text] : bad) {
    const std::string expected = expected_text;  // a named variable: CAPTURE cannot take one
    CAPTURE(expected);
    try {
      scenes::parse_scene("[joints.neck]\n" + table + "\n", "s.toml", {});
      FAIL_CHECK("accepted " << table);
    } catch (const scenes::InputError& e) {
      const std::string message = e.what();
      CAPTURE(message);
      CHECK(message.find(expected) != std::string::npos);
    }
  }
}

TEST_CASE("a range limit's shift is read with the joint and rejected where it cannot be") {
  // The shoulder's adduction limit follows flexion by default (assets/joints/resistance.toml).
  const engine::LimitShift& s =
      scenes::default_joint_resistance()[body::index_of(body::Joint::r_shoulder)]
          .axes[engine::kAbduction]
          .shift[0];
  CHECK(s.axis == engine::kFlexion);
  CHECK(s.shift_rad < 0);
  // Another joint's limit made to follow, then three shifts that cannot be.
  const auto shift = [](const std::string& table) {
    return "joints.r_knee.flexion.max_shift=" + table;
  };
  const scenes::Scene knee = scenes::parse_scene(
      "", "s.toml", {shift("{ axis = \"twist\", from_deg = 0, to_deg = 10, by_deg = -5 }")});
  const engine::LimitShift& k =
      knee.joints[body::index_of(body::Joint::r_knee)].axes[engine::kFlexion].shift[1];
  CHECK(k.axis == engine::kTwist);
  CHECK(k.shift_rad == doctest::Approx(-5 * M_PI / 180));
  const std::pair<std::string, std::string> bad[] = {
      {"{ axis = \"flexion\", from_deg = 0, to_deg = 10, by_deg = -5 }", "another axis"},
      {"{ axis = \"twist\", from_deg = 10, to_deg = 10, by_deg = -5 }", "from_deg < to_deg"},
      {"{ axis = \"twist\", from_deg = 0, to_deg = 10, by_deg = -170 }", "min_deg <= max_deg"}};
  for (const auto& [table, allowed] : bad) {
    const std::string expected = allowed;  // a named variable: CAPTURE cannot take a binding
    CAPTURE(expected);
    try {
      scenes::parse_scene("", "s.toml", {shift(table)});
      FAIL_CHECK("accepted " << table);
    } catch (const scenes::InputError& e) {
      const std::string message = e.what();
      CAPTURE(message);
      CHECK(message.find("joints.r_knee.flexion.max_shift") != std::string::npos);
      CHECK(message.find(expected) != std::string::npos);
    }
  }
}

TEST_CASE("every shipped scene's resolved scene reads back to the same scene") {
  // What occsim render, export and a rerun read: every scene in scenes/ and scenes/validation/.
  std::vector<std::string> paths;
  for (const char* folder : {"/scenes", "/scenes/validation"})
    for (const auto& e :
         std::filesystem::directory_iterator(OCCSIM_SOURCE_DIR + std::string(folder)))
      if (e.path().extension() == ".toml") paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  CHECK(paths.size() >= 20);
  for (const std::string& path : paths) {
    CAPTURE(path);
    const std::string resolved = scenes::resolved_scene_toml(scenes::read_scene_file(path, {}));
    std::string again;
    CHECK_NOTHROW(again = scenes::resolved_scene_toml(scenes::parse_scene(resolved, path, {})));
    CHECK(again == resolved);
  }
}

TEST_CASE("the resolved scene's hash is alike for scenes that resolve alike, else it differs") {
  for (const char* path : kShippedScenes) {
    CAPTURE(path);
    const scenes::Scene s = scenes::parse_scene(test::read_source_file(path), path, {});
    const scenes::Scene again = scenes::parse_scene(scenes::resolved_scene_toml(s), path, {});
    CHECK(scenes::resolved_scene_hash(again) == scenes::resolved_scene_hash(s));
  }
  const std::string path = "scenes/frontal_belted.toml";
  const std::string text = test::read_source_file(path);
  const auto hash = [&](const std::vector<std::string>& sets) {
    return scenes::resolved_scene_hash(scenes::parse_scene(text, path, sets));
  };
  const std::uint64_t base = hash({});
  // The value the file has, given again (an integer where it writes 56.0): the same document.
  CHECK(hash({"pulse.speed_kmh=56"}) == base);
  // A number one unit in its last place away, a text, a flag, an array's element: each differs.
  CHECK(hash({"pulse.speed_kmh=56.00000000000001"}) != base);
  CHECK(hash({"scene.name=other"}) != base);
  CHECK(hash({"render.enabled=false"}) != base);
  CHECK(hash({"occupant.position_m=[0.0, 0.0, -0.21]"}) != base);
}

TEST_CASE("overrides set numbers, strings without quotes, arrays and array elements") {
  const std::string text = test::read_source_file("scenes/spacewalk_roll.toml");
  const scenes::Scene s = scenes::parse_scene(
      text, "scenes/spacewalk_roll.toml",
      {"sim.duration_s=0.5", "occupant.subject=p95", "sim.gravity_mps2=[0, 0, 1.62]",
       "motion.phase.2.abduction_deg=30", "joints.r_knee.flexion.max_deg=120"});
  CHECK(s.sim.duration_s == 0.5);
  CHECK(s.occupant.subject == "p95");
  CHECK(s.sim.gravity_mps2.z() == 1.62);
  CHECK(*s.motion.phases[3].target_rad[1] == doctest::Approx(30 * M_PI / 180));
  CHECK(s.joints[body::index_of(body::Joint::r_knee)].axes[0].max_rad ==
        doctest::Approx(120 * M_PI / 180));
}

// Collects the dotted path of every leaf value of a TOML table (array elements of tables by
// index; arrays of values count as one leaf).
void leaf_keys(const toml::table& t, const std::string& prefix,
               std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (const auto& [key, node] : t) {
    const std::string k =
        prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const toml::table* sub = node.as_table()) {
      leaf_keys(*sub, k, out);
    } else if (const toml::array* a = node.as_array();
               a && !a->empty() && a->is_array_of_tables()) {
      for (std::size_t i = 0; i < a->size(); ++i)
        leaf_keys(*a->get(i)->as_table(), k + "." + std::to_string(i), out);
    } else {
      out.emplace_back(k, &node);
    }
  }
}

TEST_CASE("scene.extend adds a scene's surfaces to its base's instead of replacing them") {
  const std::string dir = std::string(OCCSIM_SOURCE_DIR) + "/scenes/";
  const scenes::Scene base = scenes::read_scene_file(dir + "frontal_belted.toml", {});
  const scenes::Scene driver = scenes::read_scene_file(dir + "driver_belted_airbag.toml", {});
  // The base's interior first, then the wheel's five parts on the steering column.
  REQUIRE(driver.surfaces.size() == base.surfaces.size() + 5);
  for (std::size_t i = 0; i < base.surfaces.size(); ++i)
    CHECK(driver.surfaces[i].name == base.surfaces[i].name);
  CHECK(driver.surfaces.back().name == "hub");
  CHECK(driver.surfaces.back().column == 0);
  // Its belt, not extended, replaces the base's: one belt, over the left shoulder.
  REQUIRE(driver.belts.size() == 1);
  CHECK(driver.belts[0].through[1].landmark == "left_shoulder");
}

TEST_CASE("every key of the scene schema rejects a value of the wrong kind, naming the key") {
  // The resolved driver_belted_airbag scene holds every key (defaults filled in, a column,
  // surfaces, belts, an airbag, meshes): each gets a value of a kind it cannot take, from the
  // command line.
  const std::string path = std::string(OCCSIM_SOURCE_DIR) + "/scenes/driver_belted_airbag.toml";
  const scenes::Scene scene = scenes::read_scene_file(path, {});
  const std::string resolved = scenes::resolved_scene_toml(scene);
  const toml::table root = toml::parse(resolved);
  std::vector<std::pair<std::string, const toml::node*>> keys;
  leaf_keys(root, "", keys);
  int rejected = 0;
  for (const auto& [key, node] : keys) {
    const std::string k = key;  // a named variable: CAPTURE cannot take a binding
    CAPTURE(k);
    // A string key gets a number; every other kind gets a string.
    const std::string wrong = node->is_string() ? "12345" : "\"wrong kind\"";
    try {
      scenes::parse_scene(resolved, path, {k + "=" + wrong});
      FAIL_CHECK("accepted " << k << "=" << wrong);
    } catch (const scenes::InputError& e) {
      CHECK(std::string(e.what()).find("--set " + k) != std::string::npos);
      ++rejected;
    }
  }
  MESSAGE(rejected << " scene keys rejected a wrong value");
  CHECK(rejected > 300);
}

// Returns the --set value that puts `x` into every number of the leaf `node` (an array of numbers
// keeps its length).
std::string every_number_set_to(const toml::node& node, const std::string& x) {
  const toml::array* a = node.as_array();
  if (!a) return x;
  std::string text = "[";
  for (std::size_t i = 0; i < a->size(); ++i) text += (i ? ", " : "") + x;
  return text + "]";
}

TEST_CASE("every number of the scene schema has a range, and a value outside it names the range") {
  // Each numeric key of the resolved frontal_belted scene gets a value far above and one far
  // below any physical one (integers: +-2e9; reals: +-1e30): at least one of the two must be
  // rejected with a message giving the key and the allowed range. Keys whose number is free in
  // both directions are listed: only positions and offsets in a frame may be (none today).
  const std::string path = std::string(OCCSIM_SOURCE_DIR) + "/scenes/frontal_belted.toml";
  const std::string resolved = scenes::resolved_scene_toml(scenes::read_scene_file(path, {}));
  std::vector<std::pair<std::string, const toml::node*>> keys;
  const toml::table root = toml::parse(resolved);
  leaf_keys(root, "", keys);
  int numeric = 0;
  int out_of_range_rejected = 0;
  std::vector<std::string> unbounded;
  for (const auto& [key, node] : keys) {
    const toml::array* a = node->as_array();
    const toml::node* first = a && !a->empty() ? a->get(0) : node;
    if (!first->is_number()) continue;
    ++numeric;
    const bool integer = first->is_integer();
    bool rejected_with_range = false;
    for (const char* sign : {"", "-"}) {
      const std::string value =
          every_number_set_to(*node, sign + std::string(integer ? "2000000000" : "1e30"));
      try {
        scenes::parse_scene(resolved, path, {key + "=" + value});
      } catch (const scenes::InputError& e) {
        const std::string message = e.what();
        const std::string k = key;  // a named variable: CAPTURE cannot take a binding
        CAPTURE(k);
        CAPTURE(message);
        CHECK(message.find("--set " + key) != std::string::npos);
        rejected_with_range = message.find("allowed") != std::string::npos;
        CHECK(rejected_with_range);
      }
    }
    if (rejected_with_range)
      ++out_of_range_rejected;
    else
      unbounded.push_back(key);
  }
  std::string list;
  for (const std::string& k : unbounded) list += " " + k;
  MESSAGE(numeric << " numeric keys, " << out_of_range_rejected
                  << " reject a value outside their range; free in both directions:" << list);
  CHECK(unbounded.empty());
  CHECK(numeric > 200);
}

TEST_CASE(
    "every string of the scene schema but names and the description rejects an unknown word") {
  // Each string key of the resolved frontal_belted scene (choices, subjects, files, segment and
  // surface names) gets a word it cannot mean; the message names the key and what is allowed.
  const std::string path = std::string(OCCSIM_SOURCE_DIR) + "/scenes/frontal_belted.toml";
  const std::string resolved = scenes::resolved_scene_toml(scenes::read_scene_file(path, {}));
  const toml::table root = toml::parse(resolved);
  std::vector<std::pair<std::string, const toml::node*>> keys;
  leaf_keys(root, "", keys);
  std::vector<std::string> free_text;
  int strings = 0;
  for (const auto& [key, node] : keys) {
    const toml::array* a = node->as_array();
    const toml::node* first = a && !a->empty() ? a->get(0) : node;
    if (!first->is_string()) continue;
    ++strings;
    const std::string value = a ? "[\"no_such_word\"]" : "no_such_word";
    try {
      scenes::parse_scene(resolved, path, {key + "=" + value});
      free_text.push_back(key);
    } catch (const scenes::InputError& e) {
      const std::string message = e.what();
      const std::string k = key;  // a named variable: CAPTURE cannot take a binding
      CAPTURE(k);
      CAPTURE(message);
      // A renamed surface is reported where the scene refers to it by its old name.
      CHECK((message.find("--set " + key) != std::string::npos ||
             message.find("is not a [[surface]] name") != std::string::npos));
      CHECK(message.find("allowed") != std::string::npos);
    }
  }
  std::string list;
  for (const std::string& k : free_text) {
    list += " " + k;
    // Only names (of the scene, its belts and their rings, surfaces nothing refers to) and the
    // description are free text.
    const bool name = (k.size() > 5 && k.compare(k.size() - 5, 5, ".name") == 0) ||
                      (k.size() > 5 && k.compare(k.size() - 5, 5, ".ring") == 0);
    CHECK_MESSAGE((name || k == "scene.description"), k << " accepts any word");
  }
  MESSAGE(strings << " string keys; free text:" << list);
  CHECK(strings > 20);
}

}  // namespace
}  // namespace occsim
