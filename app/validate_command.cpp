#include "app/validate_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <vector>

#include "app/exit_codes.h"
#include "app/number_format.h"
#include "app/validation.h"
#include "io/output_file.h"
#include "scenes/input_error.h"

namespace occsim::app {
namespace {

std::string number(double v) { return significant(v, 4); }

}  // namespace

int validate_run(const ValidateOptions& o, std::ostream& out, std::ostream& err) {
  if (!std::filesystem::is_directory(std::filesystem::path(o.root) / "scenes" / "validation"))
    throw scenes::InputError({{"command line", 0, "--root",
                               "\"" + o.root +
                                   "\" has no scenes/validation (allowed: occsim's source tree, "
                                   "where the validation cases and their data are)"}});
  std::string table = "case,kind,item,value,reference,score,verdict\n";
  std::map<std::string, CaseResult> results;
  char line[200];
  for (ValidationCase c : validation_cases(o.root)) {
    c.sets.insert(c.sets.end(), o.sets.begin(), o.sets.end());
    const CaseResult r = validate_case(c, err);
    out << c.name << "\n";
    for (const auto& [channel, rated] : r.curves) {
      std::snprintf(line, sizeof line, "  %-30s rating %.3f  %s\n", channel.c_str(),
                    rated.rating.overall, rated.rating.grade.c_str());
      out << line;
      table += c.name + ",rating," + channel + ",,," + number(rated.rating.overall) + "," +
               rated.rating.grade + "\n";
    }
    for (const auto& [band, value] : r.bands) {
      const std::string verdict = band_verdict(band, value);
      std::snprintf(line, sizeof line, "  %-30s %8.3g  published %.3g +/- %.2g  %s\n",
                    band.key.c_str(), value, band.mean, band.sd, verdict.c_str());
      out << line;
      table += c.name + ",band," + band.key + "," + number(value) + "," + number(band.mean) +
               " +/- " + number(band.sd) + ",," + verdict + "\n";
    }
    results.emplace(c.name, r);
  }
  out << "trends\n";
  for (const PublishedTrend& t : validation_trends()) {
    const double lower = summary_value(results.at(t.lower), t.key);
    const double higher = summary_value(results.at(t.higher), t.key);
    const std::string verdict = lower < higher ? "holds" : "fails";
    std::snprintf(line, sizeof line, "  %-30s %s %.3g < %s %.3g  %s\n", t.key.c_str(),
                  t.lower.c_str(), lower, t.higher.c_str(), higher, verdict.c_str());
    out << line;
    table += t.lower + " < " + t.higher + ",trend," + t.key + "," + number(lower) + "," +
             number(higher) + ",," + verdict + "\n";
  }
  io::create_folders(o.out_dir);
  const std::string path = (std::filesystem::path(o.out_dir) / "validate.csv").string();
  io::write_file(path, table);
  out << path << ": " << results.size() << " cases\n";
  return kExitOk;
}

}  // namespace occsim::app
