#include "app/comparison_files.h"

#include <cstdio>
#include <filesystem>

#include "app/number_format.h"
#include "io/output_file.h"
#include "post/objective_rating.h"

namespace occsim::app {
namespace {

std::string number(double v) { return significant(v, 6); }

}  // namespace

std::string write_comparison(const std::string& dir, const std::vector<ComparedChannel>& pairs) {
  const post::RatingConstants k;
  std::string table =
      "channel,reference,start_s,end_s,samples,shift_ms,corridor,phase,magnitude,slope,rating,"
      "grade,inner_corridor,outer_corridor\n";
  std::string curves = "channel,time_s,reference,simulation\n";
  char line[160];
  std::snprintf(line, sizeof line, "%-28s %-18s %8s %8s %8s %8s %8s %8s  %s\n", "channel",
                "reference", "shift_ms", "corridor", "phase", "magnitude", "slope", "rating",
                "grade");
  std::string shown = line;
  for (const ComparedChannel& p : pairs) {
    const std::vector<double>& t = p.rated.t_s;
    const std::vector<double>& sim = p.rated.simulation;
    const std::vector<double>& ref = p.rated.reference;
    const post::Rating& rating = p.rated.rating;
    const double start = t.front(), end = t.back(), ref_max = p.rated.reference_peak;
    const double shift_ms =
        1e3 * rating.shift_samples * (t.back() - t.front()) / static_cast<double>(t.size() - 1);
    table += p.name + "," + p.reference + "," + number(start) + "," + number(end) + "," +
             std::to_string(t.size()) + "," + number(shift_ms) + "," + number(rating.corridor) +
             "," + number(rating.phase) + "," + number(rating.magnitude) + "," +
             number(rating.slope) + "," + number(rating.overall) + "," + rating.grade + "," +
             number(k.inner_corridor * ref_max) + "," + number(k.outer_corridor * ref_max) + "\n";
    for (std::size_t i = 0; i < t.size(); ++i)
      curves += p.name + "," + number(t[i]) + "," + number(ref[i]) + "," + number(sim[i]) + "\n";
    std::snprintf(line, sizeof line, "%-28s %-18s %8.1f %8.3f %8.3f %8.3f %8.3f %8.3f  %s\n",
                  p.name.c_str(), p.reference.c_str(), shift_ms, rating.corridor, rating.phase,
                  rating.magnitude, rating.slope, rating.overall, rating.grade.c_str());
    shown += line;
  }
  io::create_folders(dir);
  io::write_file((std::filesystem::path(dir) / "compare.csv").string(), table);
  io::write_file((std::filesystem::path(dir) / "compare_curves.csv").string(), curves);
  return shown;
}

}  // namespace occsim::app
