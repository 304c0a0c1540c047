#include "scenes/anthropometry_file.h"

#include <toml++/toml.h>
#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "scenes/text_file.h"
#include "scenes/toml_reader.h"

namespace occsim::scenes {
namespace {

using body::UnitSystem;

constexpr std::string_view kUnitsHelp =
    R"(one of "in_lb" (inches, pounds) or "m_kg" (metres, kilograms))";

std::string upper(std::string_view s) {
  std::string u(s);
  std::transform(u.begin(), u.end(), u.begin(), [](unsigned char c) { return std::toupper(c); });
  return u;
}

class Parser {
 public:
  explicit Parser(std::string source) : source_(std::move(source)) {}

  AnthropometryFile parse(const toml::table& table) {
    AnthropometryFile file;
    file.name = source_;
    const bool units_ok = read_units(table, file.units);
    for (const auto& [key, node] : table) {
      const std::string k(key.str());
      if (k == "units") continue;
      if (k == "name" || k == "description") {
        if (!node.is_string())
          error(line_of(node), k, shown(node) + " is not a string (allowed: quoted text)");
        else if (k == "name")
          file.name = *node.value<std::string>();
        continue;
      }
      const body::DimensionInfo* d = body::dimension_with_symbol(k);
      if (d == nullptr) {
        unknown_key(line_of(node), k);
        continue;
      }
      const std::optional<double> value = node.value<double>();
      if (!node.is_number() || !value) {
        const std::string allowed =
            units_ok ? "a number of " + std::string(body::unit_name(d->kind, file.units))
                     : std::string("a number, in the units the file declares");
        error(line_of(node), k, shown(node) + " is not a number (allowed: " + allowed + ")");
        continue;
      }
      if (units_ok) file.anthropometry.*d->field = body::from_units(*value, d->kind, file.units);
    }
    for (const body::DimensionInfo& d : body::dimensions())
      if (!table.contains(d.symbol))
        error(1, std::string(d.symbol),
              "missing (required: " + std::string(d.description) +
                  ", one of Hanavan's 25 dimensions)");
    if (!diagnostics_.empty()) throw InputError(std::move(diagnostics_));

    check_dimensions(file, [&](const body::DimensionProblem& p) {
      return Diagnostic{source_, line_of(*table.get(p.symbol)), p.symbol, p.message};
    });
    return file;
  }

 private:
  bool read_units(const toml::table& table, UnitSystem& units) {
    const toml::node* node = table.get("units");
    if (node == nullptr) {
      error(1, "units", std::string("missing (required: ") + std::string(kUnitsHelp) + ")");
      return false;
    }
    const std::optional<std::string> text = node->value<std::string>();
    if (text && *text == "in_lb") {
      units = UnitSystem::inch_pound;
      return true;
    }
    if (text && *text == "m_kg") {
      units = UnitSystem::metre_kilogram;
      return true;
    }
    error(line_of(*node), "units",
          shown(*node) + " is not a unit system (allowed: " + std::string(kUnitsHelp) + ")");
    return false;
  }

  void unknown_key(int line, const std::string& key) {
    std::string hint;
    if (body::dimension_with_symbol(upper(key)) != nullptr)
      hint = "; did you mean " + upper(key) + "?";
    error(line, key,
          "unknown key (allowed: units, name, description and Hanavan's 25 symbols W, STAT, "
          "... HEADC" +
              hint + ")");
  }

  void error(int line, const std::string& key, std::string problem) {
    diagnostics_.push_back({source_, line, key, std::move(problem)});
  }

  std::string source_;
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace

void check_dimensions(AnthropometryFile& file,
                      const std::function<Diagnostic(const body::DimensionProblem&)>& where) {
  std::vector<Diagnostic> errors;
  for (const body::DimensionProblem& p : body::find_problems(file.anthropometry, file.units)) {
    Diagnostic d = where(p);
    if (p.is_warning) {
      d.problem += " (warning)";
      file.warnings.push_back(std::move(d));
    } else {
      errors.push_back(std::move(d));
    }
  }
  if (!errors.empty()) throw InputError(std::move(errors));
}

AnthropometryFile parse_anthropometry(std::string_view toml_text, const std::string& source) {
  return Parser(source).parse(parse_toml(toml_text, source));
}

AnthropometryFile read_anthropometry_file(const std::string& path) {
  return parse_anthropometry(read_input_file(path, "a readable TOML file"), path);
}

}  // namespace occsim::scenes
