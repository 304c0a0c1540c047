#include "app/states_file.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "app/channels_csv.h"
#include "scenes/input_error.h"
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

std::string header(const engine::Articulation& a, std::size_t drawn_points) {
  std::string h = "time_s";
  for (const int k : segment_order(a))
    for (const char* c : kPoseColumns)
      h += "," + std::string(body::name_of(a.links[k].segment)) + "_" + c;
  for (std::size_t i = 0; i < drawn_points; ++i)
    for (const char* c : kPoseColumns)
      if (c[0] == 'p') h += ",drawn_" + std::to_string(i) + "_" + c;
  return h;
}

}  // namespace

std::string states_csv(const engine::Articulation& a, const std::vector<engine::PoseFrame>& poses) {
  const std::size_t drawn = poses.empty() ? 0 : poses.front().drawn_points_W.size();
  const std::vector<int> order = segment_order(a);
  const std::string head = header(a, drawn) + "\n";
  // Each row's numbers gathered, then formatted as channels.csv's are, into room made for the
  // longest (the text is cut to what they took).
  std::vector<double> row;
  row.reserve(1 + 7 * order.size() + 3 * drawn);
  std::string out;
  out.reserve(head.size() + poses.size() * (row.capacity() * kCsvNumberChars + 1));
  out = head;
  for (const engine::PoseFrame& f : poses) {
    row.assign(1, f.time_s);
    for (const int k : order) {
      const Eigen::Vector3d& p = f.p_WScm_m[k];
      const Eigen::Quaterniond& q = f.q_WS[k];
      row.insert(row.end(), {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()});
    }
    for (const Eigen::Vector3d& p : f.drawn_points_W) row.insert(row.end(), {p.x(), p.y(), p.z()});
    const std::size_t at = out.size();
    out.resize(at + row.size() * kCsvNumberChars + 1);
    char* end = format_csv_numbers(row.data(), row.size(), &out[at]);
    *end++ = '\n';
    out.resize(static_cast<std::size_t>(end - out.data()));
  }
  return out;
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
  std::vector<engine::PoseFrame> poses;
  while (std::getline(in, line)) {
    ++n;
    std::vector<double> v;
    const char* p = line.data();
    const char* end = p + line.size();
    while (p < end) {
      double x = 0;
      const auto r = std::from_chars(p, end, x);
      if (r.ec != std::errc()) fail("\"" + line.substr(0, 40) + "...\" is not a row of numbers");
      v.push_back(x);
      p = r.ptr + (r.ptr < end && *r.ptr == ',' ? 1 : 0);
    }
    const std::size_t columns = 1 + 7 * order.size() + 3 * drawn_points;
    if (v.size() != columns)
      fail(std::to_string(v.size()) + " values (allowed: " + std::to_string(columns) + ")");
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i]))
        fail("value " + std::to_string(i + 1) + " is " + scenes::number_text(v[i]) +
             " (allowed: finite numbers, as occsim run writes)");
    if (!poses.empty() && !(v[0] > poses.back().time_s))
      fail("time " + scenes::number_text(v[0]) + " s does not follow " +
           scenes::number_text(poses.back().time_s) + " s (allowed: increasing times)");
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
    poses.push_back(std::move(f));
  }
  return poses;
}

std::size_t drawn_point_count(const scenes::Scene& scene) {
  std::size_t n = 0;
  for (const scenes::BeltFileSpec& b : scene.belts) n += b.through.size() + 2;  // with both ends
  return scene.impactor.enabled ? n + 2 : n;                                    // its face and arm
}

}  // namespace occsim::app
