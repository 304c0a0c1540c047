#include "scenes/scene_overrides.h"

#include <cctype>

#include "scenes/toml_reader.h"

namespace occsim::scenes {
namespace {

std::vector<std::string> split(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1)
    parts.push_back(key.substr(start, dot - start));
  parts.push_back(key.substr(start));
  return parts;
}

bool is_index(const std::string& part) {
  if (part.empty()) return false;
  for (char c : part)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

// Returns a table whose key "v" holds the override's value; text that is not a TOML value is
// taken as a literal string.
toml::table parse_value(const std::string& value) {
  try {
    return toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    return toml::parse("v = '''" + value + "'''");
  }
}

}  // namespace

std::vector<Diagnostic> apply_overrides(toml::table& root,
                                        const std::vector<std::string>& overrides,
                                        std::vector<std::string>& keys) {
  std::vector<Diagnostic> problems;
  for (const std::string& o : overrides) {
    const std::size_t eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      problems.push_back({"command line", 0, "--set " + o,
                          "is not an override (allowed: dotted.key=value, e.g. "
                          "sim.duration_s=0.5)"});
      continue;
    }
    const std::string key = o.substr(0, eq);
    const std::vector<std::string> parts = split(key);
    toml::node* here = &root;
    std::string walked;
    bool ok = true;
    for (std::size_t i = 0; i + 1 < parts.size() && ok; ++i) {
      walked = dotted(walked, parts[i]);
      if (toml::table* t = here->as_table()) {
        if (!t->contains(parts[i])) t->insert(parts[i], toml::table{});
        here = t->get(parts[i]);
      } else if (toml::array* a = here->as_array();
                 a && is_index(parts[i]) && std::stoul(parts[i]) < a->size()) {
        here = a->get(std::stoul(parts[i]));
      } else {
        problems.push_back({"command line", 0, "--set " + key,
                            walked + " is not a table or an index into an array of tables "
                                     "(allowed: keys of the scene schema, docs/scenes.md)"});
        ok = false;
      }
    }
    if (!ok) continue;
    toml::table* parent = here->as_table();
    if (parent == nullptr || parts.back().empty()) {
      problems.push_back({"command line", 0, "--set " + key,
                          "does not name a key in a table (allowed: keys of the scene schema, "
                          "docs/scenes.md)"});
      continue;
    }
    toml::table value;
    try {
      value = parse_value(o.substr(eq + 1));
    } catch (const toml::parse_error& e) {
      problems.push_back({"command line", 0, "--set " + key,
                          std::string(e.description()) + " (allowed: a TOML value)"});
      continue;
    }
    value.get("v")->visit([&](const auto& v) { parent->insert_or_assign(parts.back(), v); });
    keys.push_back(key);
    keys.push_back(key);
  }
  return problems;
}

}  // namespace occsim::scenes
