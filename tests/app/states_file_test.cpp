// states.csv and states.npz, the files occsim render and export read back: written poses read
// back exactly, and every way a hand-edited or damaged file can be wrong is bad input with a
// pinned message.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "app/states_file.h"
#include "body/hanavan_design.h"
#include "scenes/builtin_subjects.h"
#include "scenes/input_error.h"
#include "tests/test_support.h"

namespace occsim {
namespace {

const engine::Articulation& p50() { return test::p50_articulation(); }

// Returns two poses: every segment at one place, at t = 0 and 0.001 s, with two drawn points.
std::vector<engine::PoseFrame> two_pose_frames() {
  engine::PoseFrame f;
  f.drawn_points_W = {Eigen::Vector3d(0.25, -0.5, 1.0 / 3), Eigen::Vector3d(-1e-7, 2, 0)};
  f.p_WScm_m.assign(p50().links.size(), Eigen::Vector3d(0.1, -0.2, 0.3));
  f.q_WS.assign(p50().links.size(),
                Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d(0.6, 0, 0.8))));
  engine::PoseFrame g = f;
  g.time_s = 0.001;
  return {f, g};
}

// Returns a states.csv of two_pose_frames().
std::string two_poses() { return app::states_csv(p50(), two_pose_frames()); }

// Returns `text` with its line `n` (1-based) replaced by `line`.
std::string with_line(const std::string& text, int n, const std::string& line) {
  std::vector<std::string> lines;
  std::string current;
  for (char c : text) {
    if (c != '\n') {
      current += c;
      continue;
    }
    lines.push_back(current);
    current.clear();
  }
  lines[static_cast<std::size_t>(n - 1)] = line;
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

// Returns line `n` (1-based) of `text`.
std::string line_of(const std::string& text, int n) {
  std::size_t start = 0;
  for (int i = 1; i < n; ++i) start = text.find('\n', start) + 1;
  return text.substr(start, text.find('\n', start) - start);
}

// Returns a row of `text` with value `index` (0-based, 0 is time) replaced by `value`.
std::string row_with(const std::string& text, int row_line, std::size_t index,
                     const std::string& value) {
  std::string row = line_of(text, row_line);
  std::size_t start = 0;
  for (std::size_t i = 0; i < index; ++i) start = row.find(',', start) + 1;
  const std::size_t end = row.find(',', start);
  return row.replace(start, (end == std::string::npos ? row.size() : end) - start, value);
}

TEST_CASE("written poses read back exactly (shortest round-trip numbers)") {
  const std::vector<engine::PoseFrame> poses = app::read_states_csv(two_poses(), "s.csv", p50(), 2);
  REQUIRE(poses.size() == 2);
  REQUIRE(poses[1].drawn_points_W.size() == 2);
  CHECK(poses[1].drawn_points_W[0] == Eigen::Vector3d(0.25, -0.5, 1.0 / 3));
  CHECK(poses[1].drawn_points_W[1] == Eigen::Vector3d(-1e-7, 2, 0));
  CHECK(poses[1].time_s == 0.001);
  CHECK(poses[1].p_WScm_m[3] == Eigen::Vector3d(0.1, -0.2, 0.3));
  CHECK(poses[1].q_WS[3].angularDistance(
            Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d(0.6, 0, 0.8)))) < 1e-15);
}

TEST_CASE("poses written as states.npz read back bit for bit, as from states.csv") {
  const std::vector<engine::PoseFrame> written = two_pose_frames();
  const std::vector<engine::PoseFrame> npz =
      app::read_states_npz(app::states_npz(p50(), written), "s.npz", p50(), 2);
  const std::vector<engine::PoseFrame> csv = app::read_states_csv(two_poses(), "s.csv", p50(), 2);
  REQUIRE(npz.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(npz[i].time_s == written[i].time_s);
    CHECK(npz[i].drawn_points_W == written[i].drawn_points_W);
    CHECK(npz[i].p_WScm_m == written[i].p_WScm_m);
    for (std::size_t k = 0; k < p50().links.size(); ++k)  // both normalized alike on reading
      CHECK(npz[i].q_WS[k].coeffs() == csv[i].q_WS[k].coeffs());
  }
}

TEST_CASE("a damaged states.npz is bad input naming the row and what is wrong") {
  const std::size_t head = static_cast<std::size_t>(p50().link_of(body::Segment::head));
  const auto damaged = [](const std::function<void(std::vector<engine::PoseFrame>&)>& edit) {
    std::vector<engine::PoseFrame> poses = two_pose_frames();
    edit(poses);
    return app::states_npz(p50(), poses);
  };
  struct Case {
    std::string bytes;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"PK",
       "s.npz: archive: has no ZIP end record where occsim writes it (allowed: a "
       "channels.npz or states.npz of occsim)"},
      // A file of another scene's belts (one drawn point fewer) has other entries.
      {damaged([](auto& p) {
         for (engine::PoseFrame& f : p) f.drawn_points_W.pop_back();
       }),
       "s.npz: states: the entries are not occsim's (allowed: a states.npz written by occsim "
       "run)"},
      {damaged([&](auto& p) { p[1].p_WScm_m[head].y() = std::nan(""); }),
       "s.npz: states: row 2: value 3 is nan (allowed: finite numbers, as occsim run writes)"},
      {damaged([](auto& p) { p[1].time_s = 0; }),
       "s.npz: states: row 2: time 0 s does not follow 0 s (allowed: increasing times)"},
      {damaged([&](auto& p) { p[1].q_WS[head].w() = 0; }),
       "s.npz: states: row 2: head orientation has norm 0.247403959254523 (allowed: a unit "
       "quaternion)"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.message);
    CHECK_THROWS_WITH_AS(app::read_states_npz(c.bytes, "s.npz", p50(), 2), c.message.c_str(),
                         scenes::InputError);
  }
}

TEST_CASE("a damaged states.csv is bad input naming the line and what is wrong") {
  const std::string good = two_poses();
  struct Case {
    std::string text;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"time_s,x\n1,2\n",
       "s.csv:1: states: the header is not occsim's (allowed: a states.csv written by occsim "
       "run)"},
      {with_line(good, 3, "0.002,1,2"), "s.csv:3: states: 3 values (allowed: 112)"},
      {with_line(good, 3, "0.002,x"), "s.csv:3: states: \"0.002,x...\" is not a row of numbers"},
      {with_line(good, 3, row_with(good, 3, 2, "nan")),
       "s.csv:3: states: value 3 is nan (allowed: finite numbers, as occsim run writes)"},
      {with_line(good, 3, row_with(good, 3, 1, "inf")),
       "s.csv:3: states: value 2 is inf (allowed: finite numbers, as occsim run writes)"},
      {with_line(good, 3, row_with(good, 3, 0, "0")),
       "s.csv:3: states: time 0 s does not follow 0 s (allowed: increasing times)"},
      // qw = cos(0.25) set to 0 leaves the norm sin(0.25).
      {with_line(good, 3, row_with(good, 3, 4, "0")),
       "s.csv:3: states: head orientation has norm 0.247403959254523 (allowed: a unit "
       "quaternion)"},
  };
  // A file of another scene's belts (one drawn point fewer) has another header.
  CHECK_THROWS_WITH_AS(app::read_states_csv(good, "s.csv", p50(), 1),
                       "s.csv:1: states: the header is not occsim's (allowed: a states.csv "
                       "written by occsim run)",
                       scenes::InputError);
  for (const Case& c : cases) {
    CAPTURE(c.message);
    CHECK_THROWS_WITH_AS(app::read_states_csv(c.text, "s.csv", p50(), 2), c.message.c_str(),
                         scenes::InputError);
  }
}

}  // namespace
}  // namespace occsim
