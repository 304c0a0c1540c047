#include "scenes/gait_file.h"

#include <cmath>
#include <stdexcept>

#include "engine/csv_table.h"
#include "scenes/text_file.h"

namespace occsim::scenes {
namespace {

const Range kStride{0.4, 4, "s"};
// Double support needs a stance longer than half a stride; walking's is 58-62 % (Perry and
// Burnfield 2010), a slow walk's up to 70 %.
const Range kToeOff{51, 80, "% of the stride"};
constexpr double kRadPerDeg = M_PI / 180;

}  // namespace

void read_gait(TomlReader& in, const toml::table& t, const std::string& scene_file,
               GaitFileSpec& out, engine::GaitTable& table) {
  const std::string k = "gait";
  in.check_keys(t, k, {"table", "stride_s", "toe_off_percent", "floor"});
  out.table = in.text(t, k, "table", out.table);
  out.floor = in.text(t, k, "floor", "floor");
  const double stride_s = in.number(t, k, "stride_s", 1.1, kStride);
  out.toe_off_percent = in.number(t, k, "toe_off_percent", out.toe_off_percent, kToeOff);
  table = {};
  if (out.table.empty()) {
    if (t.contains("stride_s"))
      in.error(t.get("stride_s"), "gait.stride_s",
               "is given without a table (allowed: stride_s with gait.table)");
    return;
  }
  const std::optional<std::string> text = table_file(
      in, t.get("table"), "gait.table", out.table, scene_file,
      "a CSV file percent,hip_flexion_deg,knee_flexion_deg,ankle_dorsiflexion_deg", out.table_path);
  if (!text) return;
  try {
    const std::vector<std::vector<double>> v =
        engine::read_csv_table(*text, out.table,
                               {{"percent", 100},
                                {"hip_flexion_deg", 120},
                                {"knee_flexion_deg", 150},
                                {"ankle_dorsiflexion_deg", 60}});
    if (v[0].size() < 3 || v[0].front() != 0 || !(v[0].back() < 100))
      throw std::runtime_error(out.table +
                               ": the stride's rows do not start at 0 % and end before 100 % "
                               "(allowed: at least 3 rows, percent from 0, increasing, below "
                               "100: the stride repeats)");
    for (std::size_t i = 0; i < v[0].size(); ++i) {
      table.fraction.push_back(v[0][i] / 100);
      table.hip_rad.push_back(kRadPerDeg * v[1][i]);
      table.knee_rad.push_back(kRadPerDeg * v[2][i]);
      table.ankle_rad.push_back(kRadPerDeg * v[3][i]);
    }
    table.stride_s = stride_s;
    table.toe_off_fraction = out.toe_off_percent / 100;
  } catch (const std::runtime_error& e) {
    in.error(t.get("table"), "gait.table", e.what());
  }
}

}  // namespace occsim::scenes
