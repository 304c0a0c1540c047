#include "app/states_file.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "app/channels_csv.h"
#include "app/channels_npz.h"
#include "scenes/input_error.h"
#include "scenes/text_file.h"
#include "scenes/toml_reader.h"

namespace occsim::app {
namespace {

// occsim writes shortest round-trip doubles, so a written orientation has norm 1 to about 1e-15;
// 1e-3 also admits one edited by hand to 4 digits, and refuses a zero or unnormalized one.
constexpr double kQuaternionNormTolerance = 1e-3;

constexpr const char* kPoseColumns[] = {"px_m", "py_m", "pz_m", "qw", "qx", "qy", "qz"};

std::vector<int> segment_order(const engine::Articulation& a) {
  std::vector<int> order;
  for (body::Segment s : body::all_segments())
    if (const int k = a.link_of(s); k >= 0) order.push_back(k);
  return order;
}

// Returns the columns' names: time_s, the segments' poses, the drawn points' positions.
std::vector<std::string> column_names(const engine::Articulation& a, std::size_t drawn_points) {
  std::vector<std::string> names = {"time_s"};
  for (const int k : segment_order(a))
    for (const char* c : kPoseColumns)
      names.push_back(std::string(body::name_of(a.links[k].segment)) + "_" + c);
  for (std::size_t i = 0; i < drawn_points; ++i)
    for (const char* c : kPoseColumns)
      if (c[0] == 'p') names.push_back("drawn_" + std::to_string(i) + "_" + c);
  return names;
}

std::string header(const engine::Articulation& a, std::size_t drawn_points) {
  std::string h;
  for (const std::string& name : column_names(a, drawn_points)) h += (h.empty() ? "" : ",") + name;
  return h;
}

// Returns the poses as rows of numbers in the columns' order, one after another.
std::vector<double> pose_rows(const engine::Articulation& a,
                              const std::vector<engine::PoseFrame>& poses) {
  const std::size_t drawn = poses.empty() ? 0 : poses.front().drawn_points_W.size();
  const std::vector<int> order = segment_order(a);
  std::vector<double> rows;
  rows.reserve(poses.size() * (1 + 7 * order.size() + 3 * drawn));
  for (const engine::PoseFrame& f : poses) {
    rows.push_back(f.time_s);
    for (const int k : order) {
      const Eigen::Vector3d& p = f.p_WScm_m[k];
      const Eigen::Quaterniond& q = f.q_WS[k];
      rows.insert(rows.end(), {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()});
    }
    for (const Eigen::Vector3d& p : f.drawn_points_W)
      rows.insert(rows.end(), {p.x(), p.y(), p.z()});
  }
  return rows;
}

// Returns the pose of a row of values in the columns' order (as many as there are columns),
// following `previous` (nullptr for the first); calls `fail(problem)`, which throws, for a value
// that is not finite, a time that does not increase or an orientation that is not a unit
// quaternion.
template <class Fail>
engine::PoseFrame pose_of_row(const double* v, std::size_t columns, const engine::Articulation& a,
                              const std::vector<int>& order, std::size_t drawn_points,
                              const engine::PoseFrame* previous, const Fail& fail) {
  for (std::size_t i = 0; i < columns; ++i)
    if (!std::isfinite(v[i]))
      fail("value " + std::to_string(i + 1) + " is " + scenes::number_text(v[i]) +
           " (allowed: finite numbers, as occsim run writes)");
  if (previous && !(v[0] > previous->time_s))
    fail("time " + scenes::number_text(v[0]) + " s does not follow " +
         scenes::number_text(previous->time_s) + " s (allowed: increasing times)");
  engine::PoseFrame f;
  f.time_s = v[0];
  f.p_WScm_m.resize(a.links.size());
  f.q_WS.resize(a.links.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const double* s = &v[1 + 7 * i];
    f.p_WScm_m[order[i]] = Eigen::Vector3d(s[0], s[1], s[2]);
    const Eigen::Quaterniond q(s[3], s[4], s[5], s[6]);
    if (std::abs(q.norm() - 1) > kQuaternionNormTolerance)
      fail(std::string(body::name_of(a.links[order[i]].segment)) + " orientation has norm " +
           scenes::number_text(q.norm()) + " (allowed: a unit quaternion)");
    f.q_WS[order[i]] = q.normalized();
  }
  for (std::size_t i = 0; i < drawn_points; ++i) {
    const double* s = &v[1 + 7 * order.size() + 3 * i];
    f.drawn_points_W.emplace_back(s[0], s[1], s[2]);
  }
  return f;
}

}  // namespace

std::string states_csv(const engine::Articulation& a, const std::vector<engine::PoseFrame>& poses) {
  const std::string head = header(a, poses.empty() ? 0 : poses.front().drawn_points_W.size());
  const std::vector<double> rows = pose_rows(a, poses);
  const std::size_t columns = poses.empty() ? 0 : rows.size() / poses.size();
  // Each row formatted as channels.csv's are at float64 (exact: the poses a replay draws), into
  // room made for the longest (the text is cut to what they took).
  std::string out;
  out.reserve(head.size() + 1 + poses.size() * (columns * kCsvNumberChars + 1));
  out = head + "\n";
  for (std::size_t r = 0; r < poses.size(); ++r) {
    const std::size_t at = out.size();
    out.resize(at + columns * kCsvNumberChars + 1);
    char* end = format_csv_numbers(&rows[r * columns], columns, CsvPrecision::float64, &out[at]);
    *end++ = '\n';
    out.resize(static_cast<std::size_t>(end - out.data()));
  }
  return out;
}

std::string states_npz(const engine::Articulation& a, const std::vector<engine::PoseFrame>& poses) {
  Channels table;
  table.names = column_names(a, poses.empty() ? 0 : poses.front().drawn_points_W.size());
  table.values = pose_rows(a, poses);
  return channels_npz(table);
}

std::vector<engine::PoseFrame> read_states_csv(const std::string& text, const std::string& source,
                                               const engine::Articulation& a,
                                               std::size_t drawn_points) {
  std::istringstream in(text);
  std::string line;
  int n = 1;
  const auto fail = [&](const std::string& problem) {
    throw scenes::InputError({{source, n, "states", problem}});
  };
  if (!std::getline(in, line) || line != header(a, drawn_points))
    fail("the header is not occsim's (allowed: a states.csv written by occsim run)");
  const std::vector<int> order = segment_order(a);
  const std::size_t columns = 1 + 7 * order.size() + 3 * drawn_points;
  std::vector<engine::PoseFrame> poses;
  std::vector<double> v;
  while (std::getline(in, line)) {
    ++n;
    v.clear();
    const char* p = line.data();
    const char* end = p + line.size();
    while (p < end) {
      double x = 0;
      const auto r = std::from_chars(p, end, x);
      if (r.ec != std::errc()) fail("\"" + line.substr(0, 40) + "...\" is not a row of numbers");
      v.push_back(x);
      p = r.ptr + (r.ptr < end && *r.ptr == ',' ? 1 : 0);
    }
    if (v.size() != columns)
      fail(std::to_string(v.size()) + " values (allowed: " + std::to_string(columns) + ")");
    poses.push_back(pose_of_row(v.data(), columns, a, order, drawn_points,
                                poses.empty() ? nullptr : &poses.back(), fail));
  }
  return poses;
}

std::vector<engine::PoseFrame> read_states_npz(std::string_view bytes, const std::string& source,
                                               const engine::Articulation& a,
                                               std::size_t drawn_points) {
  const Channels table = read_channels_npz(bytes, source);
  if (table.names != column_names(a, drawn_points))
    throw scenes::InputError({{source, 0, "states",
                               "the entries are not occsim's (allowed: a states.npz written by "
                               "occsim run)"}});
  const std::vector<int> order = segment_order(a);
  const std::size_t columns = table.names.size();
  std::vector<engine::PoseFrame> poses;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const auto fail = [&](const std::string& problem) {
      throw scenes::InputError(
          {{source, 0, "states", "row " + std::to_string(r + 1) + ": " + problem}});
    };
    poses.push_back(pose_of_row(&table.values[r * columns], columns, a, order, drawn_points,
                                poses.empty() ? nullptr : &poses.back(), fail));
  }
  return poses;
}

std::vector<engine::PoseFrame> read_run_states(const std::string& run_dir,
                                               const engine::Articulation& a,
                                               std::size_t drawn_points) {
  const std::filesystem::path path = states_path(run_dir);
  const std::string bytes =
      scenes::read_input_file(path.string(), "a states.csv or states.npz written by occsim run");
  return path.extension() == ".npz" ? read_states_npz(bytes, path.string(), a, drawn_points)
                                    : read_states_csv(bytes, path.string(), a, drawn_points);
}

std::string states_path(const std::string& run_dir) {
  const std::filesystem::path npz = std::filesystem::path(run_dir) / "states.npz";
  return (std::filesystem::exists(npz) ? npz : std::filesystem::path(run_dir) / "states.csv")
      .string();
}

std::size_t drawn_point_count(const scenes::Scene& scene) {
  std::size_t n = 0;
  for (const scenes::BeltFileSpec& b : scene.belts) n += b.through.size() + 2;  // with both ends
  return scene.impactor.enabled ? n + 2 : n;                                    // its face and arm
}

}  // namespace occsim::app
