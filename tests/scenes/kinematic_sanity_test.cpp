// Kinematic sanity of every shipped crash scene, of the belted passenger swept over 20-64 km/h
// with the p5, p50 and p95 subjects, of Forman's buck at 32 and 64 km/h with either belt and of
// Haffner's pendulum at 6.7 m/s: no contact force or joint moment out of nowhere, joints within
// their ranges, legs that stay in front of the seat, no chatter, contacts entered from the front,
// criteria that do not depend on the time step, and the seating each scene describes.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include "engine/contact.h"
#include "engine/joint_angles.h"
#include "engine/joint_resistance.h"
#include "engine/seated_pose.h"
#include "post/cfc_filter.h"
#include "post/crash_report.h"
#include "scenes/assembly.h"
#include "scenes/scene_file.h"

namespace occsim {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// One run of a scene, kept with its assembly (for its contacts and body) and its scene.
struct Case {
  std::string label;
  scenes::Scene scene;
  std::unique_ptr<scenes::Assembly> assembly;
  engine::RunResult result;
  std::map<std::string, double> summary;
  const engine::Contacts* contacts = nullptr;
  std::vector<double> column(const std::string& name) const {
    return result.channels.column_values(name);
  }
};

std::unique_ptr<Case> run_case(const std::string& file, const std::vector<std::string>& sets) {
  auto c = std::make_unique<Case>();
  c->label = file;
  for (const std::string& s : sets) c->label += " --set " + s;
  c->scene = scenes::read_scene_file(std::string(OCCSIM_SOURCE_DIR) + "/" + file, sets);
  c->assembly = scenes::assemble(c->scene);
  c->result = engine::simulate(*c->assembly->world, c->assembly->elements, c->assembly->settings);
  for (const SummaryValue& v : post::add_crash_channels(c->result.channels))
    if (v.value) c->summary[v.name] = *v.value;
  for (const auto& e : c->assembly->elements)
    if (const auto* k = dynamic_cast<const engine::Contacts*>(e.get())) c->contacts = k;
  return c;
}

const char* const kSceneFiles[] = {"scenes/frontal_belted.toml",
                                   "scenes/frontal_unbelted.toml",
                                   "scenes/sled_rigid_seat_belted.toml",
                                   "scenes/validation/forman2009_standard_belt.toml",
                                   "scenes/validation/forman2009_limited_belt.toml",
                                   "scenes/frontal_belted_airbag.toml",
                                   "scenes/frontal_unbelted_airbag.toml",
                                   "scenes/driver_belted_airbag.toml",
                                   "scenes/validation/nbdl_15g_frontal.toml",
                                   "scenes/validation/kent2004_diagonal_belt.toml",
                                   "scenes/validation/haffner1996_pendulum.toml"};
constexpr std::size_t kScenes = std::size(kSceneFiles);

// Runs the cases described by (file, sets) on every core at once; returns them in order. The
// runs share nothing but immutable data (Bullet is built without its global profiler).
std::vector<std::unique_ptr<Case>> run_cases(
    const std::vector<std::pair<std::string, std::vector<std::string>>>& runs) {
  std::vector<std::unique_ptr<Case>> out(runs.size());
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  for (unsigned w = 0; w < std::max(1u, std::thread::hardware_concurrency()); ++w)
    workers.emplace_back([&] {
      for (std::size_t i; (i = next++) < runs.size();)
        out[i] = run_case(runs[i].first, runs[i].second);
    });
  for (std::thread& t : workers) t.join();
  return out;
}

// Every shipped crash scene and the belted speed sweep, each run once for all the checks (this
// file is one test program, so the runs are shared by its test cases). The subjects sit where
// frontal_belted.toml's comment seats them on the seat track (as test procedures do: a p5
// forward, a p95 rearward).
const std::vector<std::unique_ptr<Case>>& all_cases() {
  static const std::vector<std::unique_ptr<Case>> cases = [] {
    std::vector<std::pair<std::string, std::vector<std::string>>> runs;
    for (const char* f : kSceneFiles) runs.push_back({f, {}});
    const std::pair<const char*, const char*> subjects[] = {
        {"p5", "0.06"}, {"p50", "0.0"}, {"p95", "-0.04"}};
    for (const char* speed : {"20", "40", "56", "64"})
      for (const auto& [subject, track] : subjects)
        runs.push_back(
            {"scenes/frontal_belted.toml",
             {std::string("pulse.speed_kmh=") + speed, std::string("occupant.subject=") + subject,
              std::string("occupant.seat_track_m=") + track}});
    // Forman's rear-seat buck at a lower and a higher severity of its 20 g / 80 ms pulse (the
    // same trapezoid's shape scaled by its speed), with either belt: published tests of the same
    // set-up are run at other speeds, and the model must stay sane there too.
    for (const char* f : {"scenes/validation/forman2009_standard_belt.toml",
                          "scenes/validation/forman2009_limited_belt.toml"})
      for (const char* speed : {"32", "64"})
        runs.push_back({f, {std::string("pulse.speed_kmh=") + speed}});
    // Haffner's pendulum at 6.7 m/s, the thoracic probe speed of the Hybrid III's calibration
    // (49 CFR 572.34) and of the faster PMHS pendulum tests.
    runs.push_back({"scenes/validation/haffner1996_pendulum.toml", {"impactor.speed_mps=6.7"}});
    // The shipped scenes again at half the time step, for the time-step check.
    for (const char* f : kSceneFiles)
      runs.push_back({f, {"sim.time_step_s=5e-5", "sim.sample_rate_hz=20000"}});
    return run_cases(runs);
  }();
  return cases;
}

// Returns the shipped scene `i` (as kSceneFiles) at the scene's own time step.
const Case& shipped(std::size_t i) { return *all_cases()[i]; }

// Returns the shipped scene `i` at half its time step.
const Case& shipped_at_half_step(std::size_t i) {
  return *all_cases()[all_cases().size() - kScenes + i];
}

// Returns the cases every kinematic check applies to: the shipped scenes and the sweep.
std::vector<const Case*> checked_cases() {
  std::vector<const Case*> out;
  for (std::size_t i = 0; i + kScenes < all_cases().size(); ++i)
    out.push_back(all_cases()[i].get());
  return out;
}

bool belted(const Case& c) { return !c.scene.belts.empty(); }

// Returns the largest head-on-T1 flexion (deg) of the NBDL 15 g volunteers: head minus T1
// rotation, over every test and instant of the records shipped in assets/validation/nbdl.
double nbdl_largest_neck_flexion_deg() {
  auto read = [](const std::string& name) {
    std::ifstream in(std::string(OCCSIM_SOURCE_DIR) + "/assets/validation/nbdl/" + name);
    std::vector<std::vector<double>> rows;
    std::string line;
    std::getline(in, line);  // header: time_s, test_1635, ...
    while (std::getline(in, line)) {
      std::vector<double> row;
      std::stringstream cells(line);
      std::string cell;
      while (std::getline(cells, cell, ',')) row.push_back(cell.empty() ? NAN : std::stod(cell));
      rows.push_back(row);
    }
    return rows;
  };
  const auto head = read("head_y_rotation_deg.csv");
  const auto t1 = read("t1_y_rotation_deg.csv");
  double largest = 0;
  for (std::size_t i = 0; i < std::min(head.size(), t1.size()); ++i)
    for (std::size_t j = 1; j < std::min(head[i].size(), t1[i].size()); ++j)
      if (std::isfinite(head[i][j] - t1[i][j])) largest = std::max(largest, head[i][j] - t1[i][j]);
  return largest;
}

TEST_CASE("no contact force rises by more than 2 kN within one step") {
  for (const Case* c : checked_cases()) {
    CAPTURE(c->label);
    // Sampled at 10 kHz with a 1e-4 s step: consecutive samples are consecutive steps.
    REQUIRE(c->scene.sim.sample_rate_hz * c->scene.sim.time_step_s == doctest::Approx(1));
    double largest = 0;
    std::string where;
    for (const std::string& name : c->result.channels.names) {
      if (name.rfind("contact_", 0) != 0) continue;
      const std::vector<double> f = c->column(name);
      for (std::size_t i = 1; i < f.size(); ++i)
        if (f[i] - f[i - 1] > largest) largest = f[i] - f[i - 1], where = name;
    }
    MESSAGE(c->label << ": largest rise " << largest << " N in one step (" << where << ")");
    // The bound: a 0.1 ms step of any contact is at most 2 kN (the landed program's edge
    // entries made 23-83 kN in one step).
    CHECK(largest <= 2000);
  }
}

TEST_CASE(
    "no joint moment steps: each step's change is within twice the steps' beside, plus 5 N m") {
  for (const Case* c : checked_cases()) {
    CAPTURE(c->label);
    REQUIRE(c->scene.sim.sample_rate_hz * c->scene.sim.time_step_s == doctest::Approx(1));
    // A step is a change in one step far beyond the changes on either side of it; a stop pressed
    // fast rises steeply (a thousand N m/s and more) but changes about as much step to step.
    double largest = 0, when_s = 0;
    std::string where;
    const std::vector<double> t = c->column("time_s");
    for (const std::string& name : c->result.channels.names) {
      if (name.size() < 10 || name.compare(name.size() - 10, 10, "_torque_Nm") != 0) continue;
      const std::vector<double> m = c->column(name);
      for (std::size_t i = 2; i + 1 < m.size(); ++i) {
        const double change = std::abs(m[i] - m[i - 1]);
        const double beside = std::max(std::abs(m[i - 1] - m[i - 2]), std::abs(m[i + 1] - m[i]));
        if (change - 2 * beside > largest)
          largest = change - 2 * beside, where = name, when_s = t[i];
      }
    }
    MESSAGE(c->label << ": largest step " << largest << " N m (" << where << " at " << when_s
                     << " s)");
    // The bound: the stops' tissue damping once came in whole at the limit, a step of tau S'(0)
    // de/dt: 40-101 N m at the neck in every belted crash scene (the head crossing its flexion or
    // bending limit at up to 37 rad/s). 5 N m is a few percent of the neck's moments there.
    CHECK(largest <= 5);
  }
}

TEST_CASE("every joint stays within its range of motion plus 15 degrees") {
  // A human neck goes further: the NBDL volunteers flexed their heads on T1 up to 83 degrees at
  // only 15 g (2 of the 7 beyond 60 + 15); the neck's flexion is held to that instead.
  const double neck_flexion_bound_deg = nbdl_largest_neck_flexion_deg();
  CHECK(neck_flexion_bound_deg == doctest::Approx(83).epsilon(0.01));
  for (const Case* c : checked_cases()) {
    CAPTURE(c->label);
    for (body::Joint j : body::joints_of(c->scene.occupant.model)) {
      const engine::JointResistance& r = c->scene.joints[body::index_of(j)];
      const auto column_name = [&](int axis) {
        return std::string(body::name_of(j)) + "_" + engine::anatomical_axis_name(axis) + "_deg";
      };
      std::array<std::vector<double>, 3> angles_deg;
      for (int axis = 0; axis < 3; ++axis) angles_deg[axis] = c->column(column_name(axis));
      for (int axis = 0; axis < 3; ++axis) {
        const std::string name = column_name(axis);
        // Each sample against its limits there (a limit may move with another axis: the
        // shoulder's adduction with flexion), as the angle's least margin to them.
        double lo = INFINITY, hi = -INFINITY;
        for (std::size_t i = 0; i < angles_deg[axis].size(); ++i) {
          const Eigen::Vector3d a_rad =
              Eigen::Vector3d(angles_deg[0][i], angles_deg[1][i], angles_deg[2][i]) / kRadToDeg;
          const double a_deg = angles_deg[axis][i];
          lo = std::min(lo,
                        a_deg - engine::range_limit(r.axes[axis], 0, a_rad).limit_rad * kRadToDeg);
          hi = std::max(hi,
                        a_deg - engine::range_limit(r.axes[axis], 1, a_rad).limit_rad * kRadToDeg);
        }
        // Bounds on those margins: 15 degrees past either limit.
        const double min_margin_deg = -15;
        double max_margin_deg = 15;
        if (j == body::Joint::neck && axis == engine::kFlexion)
          max_margin_deg = neck_flexion_bound_deg - r.axes[axis].max_rad * kRadToDeg;
        // The ankle's dorsiflexion stop is Anderson's curve: 66 N m 15 degrees past the range,
        // growing e-fold every 1.5 degrees to the end of its data (stop_max_moment_Nm, 150 N m,
        // 16.2 degrees past). The sleds' feet, flung off the foot rest as the legs kick up and the
        // knees stop, meet it at 60 rad/s; a stop that holds them within its data holds.
        if ((j == body::Joint::r_ankle || j == body::Joint::l_ankle) && axis == engine::kFlexion) {
          const engine::StopEnd& end = r.axes[axis].stop[1];
          const double data_end_rad =
              end.growth_rad * std::log(r.stop_max_moment_Nm / end.moment_Nm + 1);
          max_margin_deg = std::max(max_margin_deg, data_end_rad * kRadToDeg);
        }
        CAPTURE(name);
        CHECK(lo >= min_margin_deg);
        CHECK(hi <= max_margin_deg);
      }
    }
  }
}

TEST_CASE("no knee ends more than 50 mm rearward of where it started: the legs stay in front") {
  for (const Case* c : checked_cases()) {
    CAPTURE(c->label);
    for (const char* knee : {"r_knee", "l_knee"}) {
      CAPTURE(knee);
      const double x = c->column(std::string(knee) + "_x_m").back();
      if (belted(*c)) {
        // Belted, the occupant ends in its rebound, pressed back into the seat: the knee is held
        // to where it started relative to the pelvis (H-point), which legs thrown up or folded
        // under the seat leave far behind (the landed program's knee ended 388 mm back).
        CHECK(x - c->column("h_point_x_m").back() >= -0.05);
      } else {
        // Unbelted, the whole body flies back off the panel with its legs straightening: no knee
        // may end under the seat, behind the cushion's front edge and below its surface.
        const engine::ContactFace* found = nullptr;
        for (const engine::ContactSurface& surface : c->contacts->surfaces())
          if (surface.name == c->scene.occupant.seat_cushion) found = &surface.faces.front();
        REQUIRE(found != nullptr);
        const engine::ContactFace& cushion = *found;
        const Eigen::Vector3d edge_W =
            cushion.point_W_m +
            cushion.half_size_m.x() * cushion.u_W.x() / std::abs(cushion.u_W.x()) * cushion.u_W;
        const engine::SeatedPose p =
            engine::seated_pose(c->assembly->model, c->assembly->articulation,
                                c->result.start_state, c->contacts->surfaces());
        const int side = std::string(knee) == "r_knee" ? 0 : 1;
        const Eigen::Vector3d end_W =
            p.knee_W_m[side] + Eigen::Vector3d(x, c->column(std::string(knee) + "_y_m").back(),
                                               c->column(std::string(knee) + "_z_m").back());
        const bool behind_edge = end_W.x() < edge_W.x();
        const bool below_surface = cushion.normal_W.dot(end_W - cushion.point_W_m) < 0;
        CHECK_FALSE((behind_edge && below_surface));
      }
    }
  }
}

TEST_CASE(
    "the pelvis shows no contact chatter: its CFC 1000 peak is at most 1.5 times its CFC 180") {
  for (const Case* c : checked_cases()) {
    CAPTURE(c->label);
    const double T = c->scene.sim.time_step_s;
    std::vector<double> axes[3];
    const char* names[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i)
      axes[i] =
          post::cfc_filter(c->column(std::string("pelvis_a") + names[i] + "_unfiltered_g"), T, 180);
    double cfc180 = 0;
    for (std::size_t k = 0; k < axes[0].size(); ++k)
      cfc180 = std::max(cfc180, std::sqrt(axes[0][k] * axes[0][k] + axes[1][k] * axes[1][k] +
                                          axes[2][k] * axes[2][k]));
    const double cfc1000 = c->summary.at("pelvis_peak_g");
    MESSAGE(c->label << ": pelvis " << cfc1000 << " g at CFC 1000, " << cfc180 << " g at CFC 180");
    // The landed program's edge entries gave 62 g against 31 g in the sled; a smooth pelvis
    // response has little content between 300 and 1650 Hz.
    CHECK(cfc1000 <= 1.5 * cfc180);
  }
}

TEST_CASE("every contact starts at the face it meets, from its front") {
  for (const Case* c : checked_cases()) {
    CAPTURE(c->label);
    REQUIRE(c->contacts != nullptr);
    // Nothing starts inside a surface (a segment there is behind its faces, not in contact).
    CHECK(c->contacts->start_penetrations().empty());
    // A contact entered from the front starts within one step's travel of the face: at most the
    // fastest point of a segment (its centre's speed plus its spin times the 0.3 m a segment's
    // surface lies from its centre at most) times the step.
    double speed = 0, spin = 0;
    for (body::Segment s : body::segments_of(c->scene.occupant.model)) {
      const std::string n(body::name_of(s));
      const std::vector<double> vx = c->column(n + "_vx_mps"), vy = c->column(n + "_vy_mps"),
                                vz = c->column(n + "_vz_mps"), wx = c->column(n + "_wx_rad_s"),
                                wy = c->column(n + "_wy_rad_s"), wz = c->column(n + "_wz_rad_s");
      for (std::size_t i = 0; i < vx.size(); ++i) {
        speed = std::max(speed, std::sqrt(vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i]));
        spin = std::max(spin, std::sqrt(wx[i] * wx[i] + wy[i] * wy[i] + wz[i] * wz[i]));
      }
    }
    const double one_step_m = (speed + 0.3 * spin) * c->scene.sim.time_step_s;
    MESSAGE(c->label << ": deepest onset " << 1e3 * c->contacts->deepest_onset().depth_m
                     << " mm, one step's travel " << 1e3 * one_step_m << " mm");
    CHECK(c->contacts->deepest_onset().depth_m <= one_step_m);
  }
}

TEST_CASE("halving the time step changes the criteria by less than 5 %") {
  // 1e-4 s is the step the crash scenes need: at 5e-5 s every criterion below moves by less
  // than the 5 % (by 1.5 % at most when this was written), or by less than a floor where
  // a scene barely moves (Kent's table-top body: its head travels 10 mm, HIC15 0.09): 2 mm for
  // an excursion (below what film analysis of sled tests resolves), 1 for HIC (1/700 of
  // FMVSS 208's HIC15 limit).
  for (std::size_t i = 0; i < kScenes; ++i) {
    const Case& coarse = shipped(i);
    const Case& fine = shipped_at_half_step(i);
    for (const char* k :
         {"hic15", "chest_3ms_g", "head_excursion_x_mm", "shoulder_belt_upper_peak_kN",
          "shoulder_belt_lower_peak_kN", "lap_belt_peak_kN", "lap_belt_inboard_peak_kN",
          "chest_deflection_max_mm"}) {
      if (!coarse.summary.count(k)) continue;
      const std::string key(k);
      const double floor = key.find("excursion") != std::string::npos ? 2.0
                           : key == "hic15"                           ? 1.0
                                                                      : 0.0;
      const double a = coarse.summary.at(k), b = fine.summary.at(k);
      CAPTURE(coarse.label);
      CAPTURE(key);
      CAPTURE(a);
      CAPTURE(b);
      CHECK(std::abs(b - a) <= std::max(0.05 * std::abs(a), floor));
    }
  }
}

// Returns the seated pose of a case at t = 0.
engine::SeatedPose seated(const Case& c) {
  return engine::seated_pose(c.assembly->model, c.assembly->articulation, c.result.start_state,
                             c.contacts->surfaces());
}

double gap_mm(const engine::SeatedPose& p, const std::string& surface) {
  for (const engine::SurfaceClearance& c : p.clearances)
    if (c.surface == surface) return 1e3 * c.clearance_m;
  return INFINITY;
}

TEST_CASE("the settled passenger sits as the scene describes it: heels down, feet on the toe pan") {
  const Case& belted = shipped(0);
  const engine::SeatedPose p = seated(belted);
  // Resting on them: within a few millimetres of the floor and the toe pan (pressed in by the
  // legs' weight on 100-200 kN/m carpet, or just touching).
  CHECK(std::abs(gap_mm(p, "floor")) < 5);
  CHECK(std::abs(gap_mm(p, "toe_pan")) < 5);
  CHECK(gap_mm(p, "seat_back") < 5);
  // The knee bolster some 50 mm ahead of the knees' fronts (the shanks' top rims), near enough
  // for the knees to meet it.
  CHECK(gap_mm(p, "knee_bolster") > 40);
  CHECK(gap_mm(p, "knee_bolster") < 80);
  const Case& sled = shipped(2);
  // The sled's comment: knee supports 60 mm ahead of the knees.
  CHECK(gap_mm(seated(sled), "knee_support") == doctest::Approx(60).epsilon(0.15));
}

}  // namespace
}  // namespace occsim
