// Crash scenes against closed forms and physical sense: the unrestrained slide, the seated
// occupant's weight, the shipped frontal scenes and their trend with speed, determinism.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>

#include "app/channels_csv.h"
#include "engine/contact.h"
#include "io/content_hash.h"
#include "post/crash_report.h"
#include "tests/scene_runner.h"
#include "tests/test_support.h"

namespace occsim {
namespace {

// FNV-1a of frontal_belted's channels.csv in the Release build with g++ 12 (see the test); other
// configurations (clang, sanitizers, no optimization) only print theirs. Last moved when the belt
// became one sliding webbing (restraints/belt.h: retractor, D-ring, sternum with a compliant
// chest, buckle tongue, lap; an emergency-locking retractor): HIC15 298.6 instead of 164.9, Nij
// 0.99 instead of 0.59, shoulder belt at the D-ring 6.1 kN instead of 4.5 kN, new payout, slid
// and chest channels; then the webbing rode on tracks across the body (the shoulder belt rolls
// 10 mm toward the neck; HIC15 298.7, new track and above-ASIS channels); then the lap points'
// angle to the pelvis and abdomen channels came, and tracked points ride before the step's
// geometry is taken (not a step late; HIC15 298.68, chest deflection 25.79 mm); then channels
// only came (every earlier column byte-identical): the belt's resultant on the body, the chest's
// force, and the CFC 180 chest channels that had been computed but not kept; then the step got
// faster with the same laws, in other orders of operations (contacts' in-plane coordinates in
// the segment frame, the swing's rotation without trigonometry, belt tensions bracketed from the
// last step's): every channel within 2e-6 of its peak (chest force) and the criteria within
// 2e-8 (HIC15 298.68, chest deflection 25.79 mm), except that the shoulder belt's point, on the
// slack belt before the pulse, rides its 5.7 mm toward the neck at 0.7 ms instead of 0.9 ms;
// then channels only came again (every earlier column byte-identical): the T8 accelerometer;
// then contact found the probes' farthest points at the end sections and carried them linearly
// between (the same points but for rounding): every channel within 2e-6 of its peak (chest
// force), except that the shoulder belt's point on the slack belt before the pulse rides its
// 5.7 mm toward the neck at 0.3 ms instead of 0.7 ms; then the chest point's balance ended
// where the unbalance is under its damping's slope times the tolerance (the same 1e-9 m):
// every channel within 4e-6 of its peak; then contact friction got a stick state (a tangential
// spring that holds a contact below mu N instead of a cap on the force per step): HIC15 298.7
// to 289.5, every belt peak within 1.1 %, femur force 0.39 to 0.41 kN; then the neck's damping
// went from 1 to 2 N m s/rad: HIC15 289.5 to 248.2, Nij 0.97 to 0.81, neck tension 2.40 to
// 2.69 kN, belt peaks within 1.4 %; then contacts damped their segments' rocking (a moment from
// the damping spread over the probes): criteria within 3 % (torso rotation 31.3 to 32.3 deg)
// but the femur force, 0.37 to 0.29 kN, and its second moment was summed entry by entry (the
// criteria within 4e-11), and its moment taken as n x (C (w x n)) instead of through a skew
// matrix (the criteria within 4e-11 again); then the seating took the ankle nearest the posed
// one among those whose toes rest on the toe pan, -11.3 degrees (round-off had picked -14.2, the
// heels 29 mm further forward): knee excursion 49.0 to 52.6 mm, lap belt 7.23 to 7.50 kN, femur
// force 0.29 to 0.34 kN, HIC15 248.8 to 252.7, the other criteria within 2 %; then the stops'
// tissue damping grew with the stiffness gained past the limit (no step as a stop engages: the
// neck's flexion moment had stepped by 101 N m at 71.7 ms) and the neck's damping went from 2
// to 3 N m s/rad: HIC15 252.7 to 231.7, Nij 0.81 to 0.78, neck tension 2.80 to 3.08 kN, neck
// flexion moment 176 to 163 N m, torso rotation 32.6 to 34.6 deg, femur force 0.34 to 0.29 kN,
// belt peaks within 1 %; then the chest's deflection and compression became the tissue's own:
// once the belt lifts off (118 ms) it comes back along its unloading line against its damping to
// its set, 17.2 mm by 130 ms, where the belt's point had gone back to 0; every other column
// byte-identical; then the webbing's default friction became one coefficient, the sliding one
// (rings 0.1, body 0.6: no slip from one balance to another within a step, which had stepped the
// shoulder belt by 419 N at 94.9 ms): HIC15 231.7 to 229.8, torso rotation 34.6 to 35.1 deg, lap
// belt 7.44 to 7.55 kN, femur force 0.29 to 0.36 kN, the other criteria within 1 %; then points
// on tracks rode under the tensions balanced with them there, not the last step's (no sawtooth
// as the shoulder belt rides in the rebound): spans within 27 N, every criterion within 0.1 %;
// then contact damping ramped in with the elastic force, not the deflection, and the edge band's
// interpolated points remembered a neighbour in front as having no compression (no 537 N step
// of the knee bolster at 51.5 ms): femur force 0.36 to 0.35 kN, neck tension 3075 to 3070 N,
// the other criteria within 0.2 %; then a section's deepest point weighed in a contact's point
// only as much as it is deeper than the section's rim points (the point no longer jumps as a
// section lying parallel to a face tilts through it): HIC15 229.9 to 231.5, lap belt 7.55 to
// 7.48 kN, neck tension 3070 to 3085 N, femur force 0.35 to 0.34 kN, the rest within 1 %; then a
// belt group's tension was found by Newton's method kept in its bracket, not regula falsi, to the
// same 1e-6 N: every criterion within 1e-9; then a contact's damping up to 10 N was in full however
// lightly it pressed (a resting foot is damped; the p95's feet had rocked on the toe pan): HIC15
// 231.5 to 231.0, head 3 ms 50.4 to 50.1 g, neck tension 3085 to 3079 N, the rest within 0.5 %;
// then a contact's elastic force was its probes' forces averaged with the weights that place it,
// not the deepest probe's (a resting foot no longer rocks in a limit cycle): HIC15 231.0 to
// 231.8, Nij 0.78 to 0.81, neck tension 3079 to 2989 N, femur force 0.34 to 0.19 kN, torso
// rotation 35.2 to 34.4 degrees, belts and chest within 1 %; then the joints a scene does not set
// kept the posture's joint angles, not its segments' directions (the wrists had started at -85
// degrees of flexion, 15 past their range): HIC15 231.8 to 233.5, neck tension 2989 to 2893 N,
// femur force 0.19 to 0.21 kN, torso rotation 34.4 to 35.0 degrees, belts and chest within 1 %.
[[maybe_unused]] constexpr std::uint64_t kPinnedFrontalBeltedHash = 0xcad279f8be210b1bull;

// A seated occupant on an unbounded, frictionless, horizontal cushion, nothing else around.
const char* const kFrictionlessSeat = R"(
[occupant]
posture = "guide_3"
placement = "cushion"
neutral = "initial"
[sim]
duration_s = 0.085
sample_rate_hz = 10000
[settle]
max_s = 1.0
energy_J = 0.001
[pulse]
shape = "half_sine"
speed_kmh = 56.0
crush_m = 0.665
[output]
channels = ["whole_body"]
[[surface]]
name = "seat_cushion"
point_m = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, -1.0]
deflection_m = [0.0, 0.03, 0.06]
force_N = [0.0, 600.0, 3000.0]
damping_Ns_per_m = 800.0
friction = 0.0
)";

engine::RunResult run_text(const std::string& toml, const std::vector<std::string>& sets,
                           std::unique_ptr<scenes::Assembly>* keep = nullptr,
                           const std::string& source = "test_scene.toml") {
  const scenes::Scene scene = scenes::parse_scene(toml, source, sets);
  std::unique_ptr<scenes::Assembly> a = scenes::assemble(scene);
  engine::RunResult r = engine::simulate(*a->world, a->elements, a->settings);
  if (keep) *keep = std::move(a);
  return r;
}

TEST_CASE(
    "an unrestrained occupant on a frictionless seat slides as the double integral of the pulse") {
  const engine::RunResult r = run_text(kFrictionlessSeat, {});
  REQUIRE(r.complete);
  const std::vector<double> t = r.channels.column_values("time_s");
  const std::vector<double> x = r.channels.column_values("com_x_m");
  const std::vector<double> px = r.channels.column_values("momentum_x_Ns");
  // The body mass from the momentum and velocity would be circular: take it from the model.
  const double mass =
      scenes::assemble(scenes::parse_scene(kFrictionlessSeat, "s.toml", {}))->model.mass_kg;
  const double v0 = px[0] / mass;  // what settling left over (millimetres per second)
  // Relative to the vehicle, a_rel = -a_vehicle = A g sin(pi t / T), so
  // x(t) = x0 + v0 t + A g (T / pi) (t - (T / pi) sin(pi t / T)).
  const double T = 2 * 0.665 / (56 / 3.6);
  const double Ag = M_PI * (56 / 3.6) / (2 * T);
  for (std::size_t i = 200; i < t.size(); i += 100) {
    const double expected = Ag * (T / M_PI) * (t[i] - (T / M_PI) * std::sin(M_PI * t[i] / T));
    CAPTURE(t[i]);
    // The issue's 0.5 %: the frictionless cushion and the uniform field leave no other
    // horizontal force; the integrator's O(dt) error is far smaller.
    CHECK(x[i] - x[0] - v0 * t[i] == doctest::Approx(expected).epsilon(0.005));
  }
}

TEST_CASE("seated at rest before the pulse, the seat and floor carry the body's weight") {
  std::unique_ptr<scenes::Assembly> a;
  run_text(test::read_source_file("scenes/frontal_belted.toml"),
           {"pulse.shape=none", "sim.duration_s=0.001", "settle.max_s=2.0", "settle.energy_J=1e-4"},
           &a, std::string(OCCSIM_SOURCE_DIR) + "/scenes/frontal_belted.toml");
  double vertical_N = 0;
  for (const auto& e : a->elements)
    if (const auto* c = dynamic_cast<const engine::Contacts*>(e.get()))
      for (const Eigen::Vector3d& f : c->surface_forces_W_N()) vertical_N -= f.z();
  const double weight_N = a->model.mass_kg * 9.80665;
  MESSAGE("seat and floor reactions " << vertical_N << " N, body weight " << weight_N << " N");
  // The issue's 1 %: the belts are snug but unloaded at t = 0, and a settled body accelerates
  // by far less than 1 % of g.
  CHECK(vertical_N == doctest::Approx(weight_N).epsilon(0.01));
}

std::map<std::string, double> frontal(const std::string& scene,
                                      const std::vector<std::string>& sets) {
  std::map<std::string, double> s = test::crash_summary(scene, sets);
  REQUIRE(!s.empty());  // complete
  return s;
}

TEST_CASE("the belted 56 km/h passenger's criteria lie where frontal crash tests put them") {
  const std::map<std::string, double> s = frontal("scenes/frontal_belted.toml", {});
  for (const char* k :
       {"hic15", "head_peak_g", "chest_3ms_g", "head_excursion_x_mm", "shoulder_belt_upper_peak_kN",
        "shoulder_belt_lower_peak_kN", "lap_belt_peak_kN", "neck_tension_peak_N", "nij"})
    MESSAGE(std::string(k) << " = " << s.at(k));
  // A belted occupant with pretensioner and load limiter meets the FMVSS 208 limits (HIC15 700,
  // chest 3 ms 60 g, neck tension 4170 N) that vehicles with such restraints are designed to.
  CHECK(s.at("hic15") < 700);
  CHECK(s.at("chest_3ms_g") < 60);
  CHECK(s.at("neck_tension_peak_N") < 4170);
  // The head decelerates at least as hard as the NBDL volunteers' heads in a 15 g sled pulse
  // (26-38 g), the compartment here peaking at 29 g.
  CHECK(s.at("head_peak_g") > 26);
  // Forward head excursion: more than the slack and belt stretch give the pelvis, less than the
  // 0.6 m to the dashboard.
  CHECK(s.at("head_excursion_x_mm") > 250);
  CHECK(s.at("head_excursion_x_mm") < 600);
  // The load limiter holds the retractor's span at 4.5 kN. Beyond the D-ring the shoulder belt
  // can carry more by the ring's friction, at most exp(mu_static pi) = 1.60 times (the capstan
  // bound for the largest wrap, mu_static 0.15), and no belt span ever pushes.
  test::SceneRun run = test::run_scene_file("scenes/frontal_belted.toml");
  const std::vector<double> spool =
      run.result.channels.column_values("belt_retractor_unfiltered_N");
  CHECK(*std::max_element(spool.begin(), spool.end()) <= 4500 + 1e-6);
  const std::vector<double> upper =
      run.result.channels.column_values("belt_shoulder_upper_unfiltered_N");
  CHECK(*std::max_element(upper.begin(), upper.end()) <= 4500 * std::exp(0.15 * M_PI));
  for (const std::string& name : run.result.channels.names)
    if (name.rfind("belt_", 0) == 0 && name.size() > 2 &&
        name.compare(name.size() - 2, 2, "_N") == 0) {
      const std::vector<double> f = run.result.channels.column_values(name);
      CHECK(*std::min_element(f.begin(), f.end()) >= 0);
    }
  CHECK(s.at("shoulder_belt_upper_peak_kN") > 3.0);
  CHECK(s.at("lap_belt_peak_kN") > 2.0);
}

TEST_CASE("frontal_belted's webbing slides through the D-ring and the buckle tongue") {
  test::SceneRun run = test::run_scene_file("scenes/frontal_belted.toml");
  const Channels& c = run.result.channels;
  const auto extreme = [&](const std::string& name, bool highest) {
    const std::vector<double> v = c.column_values(name);
    REQUIRE_MESSAGE(!v.empty(), name);
    return highest ? *std::max_element(v.begin(), v.end()) : *std::min_element(v.begin(), v.end());
  };
  // The pretensioner pulls webbing into the retractor (its 80 mm less what the 2.5 kN cap
  // stops), then the load limiter pays more out than was pulled in.
  const double pulled_in_mm = -extreme("belt_belt_payout_mm", false);
  MESSAGE("pulled in " << pulled_in_mm << " mm, paid out up to "
                       << extreme("belt_belt_payout_mm", true) << " mm");
  CHECK(pulled_in_mm > 10);
  CHECK(pulled_in_mm < 80);
  CHECK(extreme("belt_belt_payout_mm", true) > 0);
  // The torso loads the shoulder belt: the webbing the spool yields comes through the D-ring
  // toward the body.
  const double d_ring_mm = extreme("belt_belt_slid_d_ring_mm", true);
  const double tongue_mm = extreme("belt_belt_slid_buckle_mm", true);
  MESSAGE("slid through the D-ring " << d_ring_mm << " mm, the tongue " << tongue_mm << " mm");
  CHECK(d_ring_mm > 20);
  // The pelvis loads the lap belt while the torso is still held: the tongue lets webbing pass
  // from the shoulder belt into the lap belt.
  CHECK(tongue_mm > 5);
  // The chest under the belt deflects, by less than a dummy limit.
  const double chest_mm = extreme("chest_deflection_unfiltered_mm", true);
  MESSAGE("chest deflection " << chest_mm << " mm");
  CHECK(chest_mm > 10);
  CHECK(chest_mm < 63);  // FMVSS 208 (Hybrid III) limit: a limited belt stays well below it
}

TEST_CASE("a slouched occupant in a reclined, slippery seat with slack submarines") {
  // Submarining's set-up (the note: seat friction the most sensitive parameter; a slouched
  // posture, slack and a shallow lap-belt angle raise the risk): the seat back reclined to 45
  // degrees, the pelvis tilted back 60 degrees (the torso 40: slouched down the back), a cushion
  // friction of 0.1, 100 mm of slack kept by a retractor locked from t = 0, no pretensioner.
  // frontal_belted's upright occupant on a 0.4 cushion stays below the ASIS.
  const std::vector<std::string> slouched = {
      "surface.1.tilt_deg=45",
      "occupant.orientation_deg=[0, 60, 0]",
      "occupant.joint_angles_deg={ r_shoulder = [15.0, 0.0, 0.0], l_shoulder = [15.0, 0.0, 0.0], "
      "r_elbow = [70.0, 0.0, 0.0], l_elbow = [70.0, 0.0, 0.0], lumbar = [20.0, 0.0, 0.0] }",
      "belt.0.slack_m=0.1",
      "belt.0.pretensioner.enabled=false",
      "belt.0.retractor={ enabled = true, lock = \"time\", lock_s = 0.0 }"};
  std::vector<std::string> slippery = slouched, gripping = slouched;
  slippery.push_back("surface.0.friction=0.1");
  gripping.push_back("surface.0.friction=0.4");
  const std::map<std::string, double> normal = frontal("scenes/frontal_belted.toml", {});
  const std::map<std::string, double> slid = frontal("scenes/frontal_belted.toml", slippery);
  const std::map<std::string, double> held = frontal("scenes/frontal_belted.toml", gripping);
  for (const auto* s : {&normal, &slid, &held})
    MESSAGE("lap belt above the ASIS at most "
            << s->at("lap_belt_above_asis_max_mm") << " mm, abdomen "
            << s->at("abdomen_penetration_max_mm") << " mm, angle to the pelvis at 3 kN "
            << s->at("lap_belt_pelvis_angle_deg") << " deg");
  CHECK(normal.at("submarining") == 0);
  CHECK(normal.count("submarining_time_ms") == 0);
  CHECK(normal.at("lap_belt_above_asis_max_mm") < 0);
  CHECK(normal.at("abdomen_penetration_max_mm") == 0);
  CHECK(slid.at("submarining") == 1);
  CHECK(slid.at("submarining_time_ms") > 0);
  // Well over the iliac crest (the 20 mm band over which the pelvis lets go), into the abdomen.
  CHECK(slid.at("lap_belt_above_asis_max_mm") > 20);
  CHECK(slid.at("abdomen_penetration_max_mm") > 10);
  // The cushion's friction holds the pelvis back: the belt rides less far over the ASIS.
  CHECK(held.at("lap_belt_above_asis_max_mm") < slid.at("lap_belt_above_asis_max_mm") - 20);
  // The upright occupant's lap belt pulls more squarely on the pelvis than the slouched one's.
  CHECK(normal.at("lap_belt_pelvis_angle_deg") > slid.at("lap_belt_pelvis_angle_deg"));
}

TEST_CASE("without belts the head travels much further and stops against the interior") {
  const std::map<std::string, double> belted = frontal("scenes/frontal_belted.toml", {});
  const std::map<std::string, double> unbelted = frontal("scenes/frontal_unbelted.toml", {});
  MESSAGE("head excursion belted " << belted.at("head_excursion_x_mm") << " mm, unbelted "
                                   << unbelted.at("head_excursion_x_mm") << " mm");
  CHECK(unbelted.at("head_excursion_x_mm") > 1.5 * belted.at("head_excursion_x_mm"));
  // Unbelted, the knees cross the 48 mm to the bolster and crush it, loading the femurs as the
  // pelvis stops on them (FMVSS 208 allows 10 kN); belted, the lap belt holds them near it.
  CHECK(unbelted.at("knee_excursion_x_mm") > 100);
  CHECK(belted.at("knee_excursion_x_mm") < 60);
  CHECK(unbelted.at("femur_force_peak_kN") > 3);
  CHECK(unbelted.at("femur_force_peak_kN") > 4 * belted.at("femur_force_peak_kN"));
  test::SceneRun run = test::run_scene_file("scenes/frontal_unbelted.toml");
  const std::vector<double> windshield = run.result.channels.column_values("contact_windshield_N");
  const std::vector<double> dashboard = run.result.channels.column_values("contact_dashboard_N");
  const std::vector<double> knees = run.result.channels.column_values("contact_knee_bolster_N");
  // The strikes: knees on the bolster, then the upper body on the dashboard and windshield.
  CHECK(*std::max_element(knees.begin(), knees.end()) > 1000);
  CHECK(*std::max_element(dashboard.begin(), dashboard.end()) +
            *std::max_element(windshield.begin(), windshield.end()) >
        1000);
}

TEST_CASE("every criterion of the belted passenger grows with impact speed from 20 to 64 km/h") {
  std::vector<std::map<std::string, double>> runs;
  for (const char* speed : {"20", "40", "64"})
    runs.push_back(
        frontal("scenes/frontal_belted.toml", {std::string("pulse.speed_kmh=") + speed}));
  for (const char* k :
       {"hic15", "head_peak_g", "chest_3ms_g", "pelvis_peak_g", "head_excursion_x_mm",
        "shoulder_belt_lower_peak_kN", "lap_belt_peak_kN", "neck_tension_peak_N", "nij",
        "chest_deflection_max_mm", "viscous_criterion_max_mps"}) {
    const std::string key(k);
    CAPTURE(key);
    MESSAGE(key << ": " << runs[0].at(k) << ", " << runs[1].at(k) << ", " << runs[2].at(k));
    CHECK(runs[1].at(k) > runs[0].at(k));
    CHECK(runs[2].at(k) > runs[1].at(k));
  }
  // The load-limited D-ring side saturates at its cap instead: it may not fall.
  CHECK(runs[2].at("shoulder_belt_upper_peak_kN") >=
        0.99 * runs[1].at("shoulder_belt_upper_peak_kN"));
}

TEST_CASE("Forman 2009: a force-limited belt lowers belt force and spine load, turns the torso") {
  // PMHS at 48 km/h, 20 g / 80 ms (the note's table): standard belt 7.8 +/- 0.6 kN at the
  // shoulder and 44 +/- 1.4 g mid-spine (T8) 3 ms; pretensioner and progressive limiter 4.4 +/-
  // 0.13 kN and 34 +/- 3.8 g, with more forward torso rotation. One set of defaults, no tuning to
  // these cases: the trends are asserted, the values printed against the bands
  // (docs/restraints.md).
  const std::map<std::string, double> standard =
      frontal("scenes/validation/forman2009_standard_belt.toml", {});
  const std::map<std::string, double> limited =
      frontal("scenes/validation/forman2009_limited_belt.toml", {});
  for (const char* k :
       {"shoulder_belt_upper_peak_kN", "t8_3ms_g", "chest_3ms_g", "torso_forward_rotation_peak_deg",
        "head_excursion_x_mm", "chest_deflection_max_mm"})
    MESSAGE(std::string(k) << ": standard " << standard.at(k) << ", limited " << limited.at(k));
  CHECK(limited.at("shoulder_belt_upper_peak_kN") < standard.at("shoulder_belt_upper_peak_kN"));
  // Forman's mid-spine accelerometer sat at T8.
  CHECK(limited.at("t8_3ms_g") < standard.at("t8_3ms_g"));
  CHECK(limited.at("torso_forward_rotation_peak_deg") >
        standard.at("torso_forward_rotation_peak_deg"));
  // Forman 2008 (dummies, same buck): the limited belt cut chest deflection.
  CHECK(limited.at("chest_deflection_max_mm") < standard.at("chest_deflection_max_mm"));
}

TEST_CASE("two runs of the same scene give byte-identical channels") {
  const test::SceneRun a =
      test::run_scene_file("scenes/frontal_belted.toml", {"sim.duration_s=0.05"});
  const test::SceneRun b =
      test::run_scene_file("scenes/frontal_belted.toml", {"sim.duration_s=0.05"});
  CHECK(app::channels_csv(a.result.channels, app::CsvPrecision::float64) ==
        app::channels_csv(b.result.channels, app::CsvPrecision::float64));
}

TEST_CASE("frontal_belted's channels hash to the value pinned for this build configuration") {
  // Bullet and occsim are bitwise repeatable with the same binary (Release, g++ 12, Debian's
  // Bullet 3.24 float64); a change of physics, order of operations or compiler moves the hash.
  // Update the pinned value deliberately, with the reason, when such a change is intended.
  const test::SceneRun run = test::run_scene_file("scenes/frontal_belted.toml");
  const std::string csv = app::channels_csv(run.result.channels, app::CsvPrecision::float64);
  const std::uint64_t hash = io::ContentHash().add(csv).value();
  MESSAGE("frontal_belted channels.csv: " << csv.size() << " bytes, FNV-1a " << hash);
#if defined(__OPTIMIZE__) && !defined(__clang__) && !defined(OCCSIM_SANITIZED)
  // glibc's libm picks FMA code paths at run time: the pinned value is for x86-64 CPUs with FMA
  // and AVX2 (all current ones), where sin, cos and atan2 take the same path.
  if (__builtin_cpu_supports("fma") && __builtin_cpu_supports("avx2"))
    CHECK(hash == kPinnedFrontalBeltedHash);
#endif
}

TEST_CASE("small subjects run the frontal crash to the end: a 1.50 m, 45 kg body and Huston's f5") {
  // Their limbs' twist inertias are small enough that the default 5 ms stop damping would exceed
  // what the 1e-4 s step holds about the shoulders' and knees' twist: it is capped there
  // (engine/joint_resistance.h), as run.log says, instead of the scene being refused.
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{"occupant.stature_m=1.50", "occupant.mass_kg=45"},
        std::vector<std::string>{"occupant.model=huston17", "occupant.subject=f5"}}) {
    CAPTURE(sets.back());
    const std::map<std::string, double> summary =
        test::crash_summary("scenes/frontal_belted.toml", sets);
    REQUIRE(!summary.empty());  // complete: the run did not go unstable
    // Belted: the head moves forward, less than an unbelted occupant's half metre.
    CHECK(summary.at("head_excursion_x_mm") > 100);
    CHECK(summary.at("head_excursion_x_mm") < 500);
  }
}

}  // namespace
}  // namespace occsim
