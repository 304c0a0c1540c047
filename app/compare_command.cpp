#include "app/compare_command.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <vector>

#include "app/channels_csv.h"
#include "app/comparison_files.h"
#include "app/curve_rating.h"
#include "app/exit_codes.h"
#include "app/isomme_export.h"
#include "app/plot.h"
#include "app/run_channels.h"
#include "engine/pulse.h"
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

// Returns the factor that takes values in an ISO-MME channel's unit `from` to occsim's `to`
// (g, N, Nm or mm), or nothing for a unit it does not know.
std::optional<double> unit_factor(std::string from, const std::string& to) {
  from.erase(std::remove(from.begin(), from.end(), ' '), from.end());
  struct Known {
    const char* to;
    std::vector<const char*> units;
    double factor;
  };
  const Known known[] = {
      {"g", {"g", "G"}, 1},
      {"g", {"m/s**2", "m/(s*s)", "m/s^2", "m/s2", "m/(s**2)"}, 1 / engine::kStandardGravity},
      {"N", {"N"}, 1},
      {"N", {"kN"}, 1e3},
      {"Nm", {"Nm", "N*m", "N.m"}, 1},
      {"Nm", {"kNm", "kN*m", "kN.m"}, 1e3},
      {"mm", {"mm"}, 1},
      {"mm", {"m"}, 1e3},
      {"mm", {"cm"}, 10},
  };
  for (const Known& k : known)
    if (to == k.to && std::find(k.units.begin(), k.units.end(), from) != k.units.end())
      return k.factor;
  return std::nullopt;
}

// Returns the curve with its values times `factor` (a zero stays 0, not -0, where the sign turns).
Curve scaled(Curve c, double factor) {
  for (double& y : c.y) y = 0.0 + y * factor;
  return c;
}

// A reference: its curves by name, and the pairs its channel codes make with occsim's channels.
struct Reference {
  // By name: a CSV's columns; an ISO-MME channel under its code and its name, and in occsim's
  // unit and sign under a label of its own (below).
  std::map<std::string, Curve> curves;
  // ISO-MME channels whose codes occsim writes (app::coded_channel): (occsim's channel, the
  // curve's label: the code, "-CODE" where negated, "CODE in g" where scaled, "-CODE in g").
  std::vector<std::pair<std::string, std::string>> coded;
};

// Returns the reference read from `path`.
Reference read_reference(const std::string& path) {
  if (!fs::exists(path))
    throw scenes::InputError({{path, 0, "reference",
                               "is missing (allowed: a CSV with time_s, or an ISO-MME data set)"}});
  if (!is_isomme(path)) {
    const Channels c = read_channels_csv(scenes::read_input_file(path, "a reference CSV"), path);
    if (c.names.front() != "time_s")
      throw scenes::InputError(
          {{path, 1, "header", "\"" + c.names.front() + "\" comes first (allowed: time_s first)"}});
    return {curves_of(c), {}};
  }
  namespace isomme = scenes::isomme;
  const isomme::DataSet set = isomme::read_data_set(path);
  Reference r;
  for (std::size_t i = 0; i < set.channels.size(); ++i) {
    const std::vector<isomme::Field>& header = set.channels[i].header;
    const Curve curve{isomme::channel_times_s(set, i), set.channels[i].samples};
    for (const char* field : {"Channel code", "Name of the channel"})
      if (const auto name = isomme::value_of(header, field)) r.curves[*name] = curve;
    const std::optional<std::string> code = isomme::value_of(header, "Channel code");
    const std::optional<CodedChannel> occsim = code ? coded_channel(*code) : std::nullopt;
    const std::optional<std::string> unit = isomme::value_of(header, "Unit");
    const std::optional<double> factor =
        occsim && unit ? unit_factor(*unit, occsim->unit) : std::nullopt;
    if (!factor) continue;
    const std::string label =
        (occsim->polarity < 0 ? "-" : "") + *code + (*factor != 1 ? " in " + occsim->unit : "");
    r.curves[label] = scaled(curve, *factor * occsim->polarity);
    r.coded.emplace_back(occsim->name, label);
  }
  return r;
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
  reference[name] = scaled(negated->second, -1);
  return true;
}

std::vector<Pair> pairs_of(const CompareOptions& o, const std::map<std::string, Curve>& run,
                           Reference& ref) {
  std::map<std::string, Curve>& reference = ref.curves;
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
  if (o.channels.empty()) {
    for (const auto& [name, curve] : reference)
      if (run.count(name)) pairs.push_back({name, name});
    // Then a data set of another tool: the run's channels that one of its codes records (two,
    // in a test of two occupants, are left to --channel).
    std::map<std::string, int> codes_of;
    for (const auto& [name, label] : ref.coded) ++codes_of[name];
    for (const std::pair<std::string, std::string>& coded : ref.coded) {
      const std::string& name = coded.first;  // a named variable: a lambda cannot take a binding
      if (codes_of[name] == 1 && run.count(name) &&
          std::none_of(pairs.begin(), pairs.end(), [&](const Pair& p) { return p.name == name; }))
        pairs.push_back({name, coded.second});
    }
  }
  if (pairs.empty() && problems.empty())
    problems.push_back({"command line", 0, "--channel",
                        "missing: the run and " + o.reference +
                            " have no channel name or code in common (allowed: NAME=REF_NAME, e.g. "
                            "head_x_accel_g=test_1635)"});
  if (!problems.empty()) throw scenes::InputError(std::move(problems));
  return pairs;
}

}  // namespace

int compare_run(const CompareOptions& o, std::ostream& out, std::ostream& err) {
  const std::map<std::string, Curve> run = curves_of(read_run_channels(o.run_dir));
  Reference reference = read_reference(o.reference);
  const std::vector<Pair> pairs = pairs_of(o, run, reference);
  std::vector<ComparedChannel> compared;
  for (const Pair& p : pairs)
    compared.push_back({p.name, p.reference,
                        rate_curve(run.at(p.name), reference.curves.at(p.reference), o.reference,
                                   p.reference, p.name)});
  const fs::path dir = o.out_dir.empty() ? fs::path(o.run_dir) / "compare" : fs::path(o.out_dir);
  out << write_comparison(dir.string(), compared);
  if (o.plot && make_plots("compare", dir.string(), err) == PlotOutcome::failed)
    return kExitNoPlots;
  out << (dir / "compare.csv").string() << ": " << pairs.size() << " channels rated\n";
  return kExitOk;
}

}  // namespace occsim::app
