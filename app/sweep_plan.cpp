#include "app/sweep_plan.h"

#include <cmath>
#include <sstream>

#include "scenes/input_error.h"
#include "scenes/toml_reader.h"

namespace occsim::app {
namespace {

[[noreturn]] void bad_param(const std::string& text, const std::string& problem) {
  throw scenes::InputError({{"command line", 0, "--param " + text, problem}});
}

std::vector<std::string> split(const std::string& s, char c) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t at; (at = s.find(c, start)) != std::string::npos; start = at + 1)
    parts.push_back(s.substr(start, at - start));
  parts.push_back(s.substr(start));
  return parts;
}

bool number(const std::string& s, double& x) {
  std::istringstream in(s);
  return static_cast<bool>(in >> x) && in.peek() == std::char_traits<char>::eof();
}

}  // namespace

SweepParam parse_param(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    bad_param(text, "is not a sweep parameter (allowed: key=start:stop:step or key=a,b,c)");
  SweepParam p{text.substr(0, eq), {}};
  const std::string spec = text.substr(eq + 1);
  const std::vector<std::string> range = split(spec, ':');
  if (range.size() == 3) {
    double a = 0, b = 0, step = 0;
    if (!number(range[0], a) || !number(range[1], b) || !number(range[2], step) || step <= 0 ||
        b < a)
      bad_param(text,
                "is not a range (allowed: start:stop:step with numbers, step > 0, stop >= "
                "start)");
    // The stop is included when it lies on the grid (to a millionth of a step).
    // (Compared as a double: a range of 1e74 steps must be refused, not cast to long.)
    const double last = std::floor((b - a) / step + 1e-6);
    if (!(last < kMaxRangeValues))
      bad_param(text, "makes more than " + std::to_string(kMaxRangeValues) +
                          " values (allowed: up to " + std::to_string(kMaxRangeValues) + ")");
    const long n = static_cast<long>(last);
    for (long i = 0; i <= n; ++i)
      p.values.push_back(scenes::number_text(a + static_cast<double>(i) * step));
  } else if (range.size() == 1) {
    p.values = split(spec, ',');
    for (const std::string& v : p.values)
      if (v.empty()) bad_param(text, "has an empty value (allowed: a,b,c)");
  } else {
    bad_param(text, "is not a range or a list (allowed: key=start:stop:step or key=a,b,c)");
  }
  return p;
}

std::vector<SweepCase> SweepPlan::cases() const {
  std::vector<SweepCase> all(1);
  for (const SweepParam& p : params) {
    std::vector<SweepCase> next;
    for (const SweepCase& c : all)
      for (const std::string& v : p.values) {
        SweepCase n = c;
        n.id += (n.id.empty() ? "" : "__") + p.key + "=" + v;
        n.values.push_back(v);
        n.sets.push_back(p.key + "=" + v);
        next.push_back(std::move(n));
      }
    all = std::move(next);
  }
  return all;
}

double SweepPlan::case_count() const {
  double n = 1;
  for (const SweepParam& p : params) n *= static_cast<double>(p.values.size());
  return n;
}

void check_case_count(const SweepPlan& plan) {
  if (plan.case_count() <= kMaxSweepCases) return;
  std::string counts;
  for (const SweepParam& p : plan.params)
    counts += (counts.empty() ? "" : " x ") + std::to_string(p.values.size());
  throw scenes::InputError(
      {{"command line", 0, "--param",
        "the parameters make " + scenes::number_text(plan.case_count()) + " cases (" + counts +
            " values; allowed: up to " + scenes::number_text(kMaxSweepCases) + " cases)"}});
}

std::string plan_text(const SweepPlan& plan) {
  std::string text = "scene=" + plan.scene_path + "\n";
  for (const SweepParam& p : plan.params) {
    text += "param=" + p.key + "=";
    for (std::size_t i = 0; i < p.values.size(); ++i) text += (i ? "," : "") + p.values[i];
    text += "\n";
  }
  return text;
}

SweepPlan parse_plan(const std::string& text, const std::string& source) {
  SweepPlan plan;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.rfind("scene=", 0) == 0)
      plan.scene_path = line.substr(6);
    else if (line.rfind("param=", 0) == 0)
      plan.params.push_back(parse_param(line.substr(6)));
    else
      throw scenes::InputError({{source, n, "plan",
                                 "\"" + line +
                                     "\" is not a plan line "
                                     "(allowed: a sweep.plan written by occsim sweep)"}});
  }
  if (plan.scene_path.empty())
    throw scenes::InputError(
        {{source, 0, "scene", "missing (allowed: a sweep.plan written by occsim sweep)"}});
  if (plan.case_count() > kMaxSweepCases)
    throw scenes::InputError({{source, 0, "plan",
                               "makes " + scenes::number_text(plan.case_count()) +
                                   " cases (allowed: up to " +
                                   scenes::number_text(kMaxSweepCases) + ")"}});
  return plan;
}

}  // namespace occsim::app
