#include "app/compare_command.h"

#include <filesystem>
#include <map>

#include "app/channels_csv.h"
#include "app/comparison_files.h"
#include "app/curve_rating.h"
#include "app/exit_codes.h"
#include "app/plot.h"
#include "app/run_channels.h"
#include "scenes/input_error.h"
#include "scenes/isomme_reader.h"
#include "scenes/text_file.h"

namespace occsim::app {
namespace {

namespace fs = std::filesystem;

std::map<std::string, Curve> curves_of(const Channels& c) {
  std::map<std::string, Curve> curves;
  const std::vector<double> t = c.column_values("time_s");
  for (const std::string& name : c.names)
    if (name != "time_s") curves[name] = {t, c.column_values(name)};
  return curves;
}

bool is_isomme(const fs::path& p) { return fs::is_directory(p) || p.extension() == ".mme"; }

// Returns the reference's curves by name (an ISO-MME channel under its code and its name).
std::map<std::string, Curve> read_reference(const std::string& path) {
  if (!fs::exists(path))
    throw scenes::InputError({{path, 0, "reference",
                               "is missing (allowed: a CSV with time_s, or an ISO-MME data set)"}});
  if (!is_isomme(path)) {
    const Channels c = read_channels_csv(scenes::read_input_file(path, "a reference CSV"), path);
    if (c.names.front() != "time_s")
      throw scenes::InputError(
          {{path, 1, "header", "\"" + c.names.front() + "\" comes first (allowed: time_s first)"}});
    return curves_of(c);
  }
  namespace isomme = scenes::isomme;
  const isomme::DataSet set = isomme::read_data_set(path);
  std::map<std::string, Curve> curves;
  for (std::size_t i = 0; i < set.channels.size(); ++i) {
    const Curve curve{isomme::channel_times_s(set, i), set.channels[i].samples};
    for (const char* field : {"Channel code", "Name of the channel"})
      if (const auto name = isomme::value_of(set.channels[i].header, field)) curves[*name] = curve;
  }
  return curves;
}

std::string names_of(const std::map<std::string, Curve>& curves) {
  std::string list;
  for (const auto& [name, curve] : curves) {
    if (list.size() > 300) return list + ", ...";
    list += (list.empty() ? "" : ", ") + name;
  }
  return list;
}

struct Pair {
  std::string name, reference;
};

// Returns whether the reference has the curve `name`; "-NAME", where the reference has no
// curve of that name, is NAME's curve negated (a record in J211's polarity against an occsim
// channel signed otherwise: chest deflection), added to `reference`.
bool find_reference(std::map<std::string, Curve>& reference, const std::string& name) {
  if (reference.count(name)) return true;
  if (name.size() < 2 || name.front() != '-') return false;
  const auto negated = reference.find(name.substr(1));
  if (negated == reference.end()) return false;
  Curve c = negated->second;
  for (double& y : c.y) y = 0.0 - y;  // not -y: a zero stays 0, not -0
  reference[name] = std::move(c);
  return true;
}

std::vector<Pair> pairs_of(const CompareOptions& o, const std::map<std::string, Curve>& run,
                           std::map<std::string, Curve>& reference) {
  std::vector<Pair> pairs;
  std::vector<scenes::Diagnostic> problems;
  for (const std::string& spec : o.channels) {
    const std::size_t eq = spec.find('=');
    const Pair p =
        eq == std::string::npos ? Pair{spec, spec} : Pair{spec.substr(0, eq), spec.substr(eq + 1)};
    if (!run.count(p.name))
      problems.push_back(
          {"command line", 0, "--channel",
           "\"" + p.name + "\" is no channel of the run (allowed: " + names_of(run) + ")"});
    if (!find_reference(reference, p.reference))
      problems.push_back({"command line", 0, "--channel",
                          "\"" + p.reference + "\" is no channel of " + o.reference +
                              " (allowed: " + names_of(reference) + ")"});
    pairs.push_back(p);
  }
  if (o.channels.empty())
    for (const auto& [name, curve] : reference)
      if (run.count(name)) pairs.push_back({name, name});
  if (pairs.empty() && problems.empty())
    problems.push_back({"command line", 0, "--channel",
                        "missing: the run and " + o.reference +
                            " have no channel name in common (allowed: NAME=REF_NAME, e.g. "
                            "head_x_accel_g=test_1635)"});
  if (!problems.empty()) throw scenes::InputError(std::move(problems));
  return pairs;
}

}  // namespace

int compare_run(const CompareOptions& o, std::ostream& out, std::ostream& err) {
  const std::map<std::string, Curve> run = curves_of(read_run_channels(o.run_dir));
  std::map<std::string, Curve> reference = read_reference(o.reference);
  const std::vector<Pair> pairs = pairs_of(o, run, reference);
  std::vector<ComparedChannel> compared;
  for (const Pair& p : pairs)
    compared.push_back(
        {p.name, p.reference,
         rate_curve(run.at(p.name), reference.at(p.reference), o.reference, p.reference, p.name)});
  const fs::path dir = o.out_dir.empty() ? fs::path(o.run_dir) / "compare" : fs::path(o.out_dir);
  out << write_comparison(dir.string(), compared);
  if (o.plot && make_plots("compare", dir.string(), err) == PlotOutcome::failed)
    return kExitNoPlots;
  out << (dir / "compare.csv").string() << ": " << pairs.size() << " channels rated\n";
  return kExitOk;
}

}  // namespace occsim::app
