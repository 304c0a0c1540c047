#include "scenes/builtin_subjects.h"

#include <map>
#include <mutex>
#include <sstream>

#include "body/stature_mass_subject.h"
#include "scenes/embedded_assets.h"

namespace occsim::scenes {
namespace {

constexpr std::string_view kFolder = "subjects/";
constexpr std::string_view kSuffix = ".toml";

}  // namespace

const std::vector<std::string>& builtin_subject_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const EmbeddedFile& f : embedded_assets())
      if (f.path.substr(0, kFolder.size()) == kFolder)
        n.emplace_back(
            f.path.substr(kFolder.size(), f.path.size() - kFolder.size() - kSuffix.size()));
    return n;
  }();
  return names;
}

std::optional<AnthropometryFile> builtin_subject(std::string_view name) {
  // Each parsed once per process: the assets are part of the program, and a sweep's case reads
  // its subject three times (the scene's check, settling and assembly: 0.1 ms each).
  static std::mutex mutex;
  static std::map<std::string, AnthropometryFile, std::less<>> parsed;
  const std::lock_guard<std::mutex> lock(mutex);
  if (const auto found = parsed.find(name); found != parsed.end()) return found->second;
  const std::string path = std::string(kFolder) + std::string(name) + std::string(kSuffix);
  const std::optional<std::string_view> text = embedded_asset(path);
  if (!text) return std::nullopt;
  return parsed.emplace(name, parse_anthropometry(*text, "assets/" + path)).first->second;
}

std::vector<body::Anthropometry> builtin_composites() {
  std::vector<body::Anthropometry> composites;
  for (const std::string& name : builtin_subject_names())
    composites.push_back(builtin_subject(name)->anthropometry);
  return composites;
}

AnthropometryFile stature_mass_subject(double stature_m, double mass_kg, const std::string& sex,
                                       const Diagnostic& stature_at, const Diagnostic& mass_at,
                                       const Diagnostic& sex_at) {
  std::vector<Diagnostic> problems;
  const auto at = [&](const Diagnostic& where, const std::string& problem) {
    Diagnostic d = where;
    d.problem = problem;
    problems.push_back(std::move(d));
  };
  if (sex != "male")
    at(sex_at, "\"" + sex + "\" has no composite subjects to take proportions from (allowed: "
               "male: Hanavan's p5..p95 are men)");
  for (const body::DimensionProblem& p : body::stature_mass_problems(stature_m, mass_kg))
    at(p.symbol == "stature_m" ? stature_at : mass_at, p.message);
  if (!problems.empty()) throw InputError(std::move(problems));
  AnthropometryFile file;
  std::ostringstream name;
  name << "stature " << stature_m << " m, mass " << mass_kg << " kg";
  file.name = name.str();
  file.units = body::UnitSystem::metre_kilogram;
  file.anthropometry = body::subject_from_stature_mass(stature_m, mass_kg, builtin_composites());
  check_dimensions(file, [&](const body::DimensionProblem& p) {
    Diagnostic d = p.symbol == "W" ? mass_at : stature_at;
    d.problem = "the subject's " + p.symbol + ": " + p.message;
    return d;
  });
  return file;
}

int percentile_of(std::string_view builtin_name) {
  return std::stoi(std::string(builtin_name.substr(1)));
}

}  // namespace occsim::scenes
