#include "scenes/toml_reader.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace occsim::scenes {
namespace {

// Returns the number of single-character edits between two keys (for "did you mean").
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string number_text(double x) {
  std::ostringstream out;
  out << std::setprecision(15) << x;
  return out.str();
}

int line_of(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

std::string shown(const toml::node& node) {
  if (node.is_string()) return '"' + *node.value<std::string>() + '"';
  if (node.is_floating_point()) return number_text(*node.value<double>());
  if (const toml::array* array = node.as_array()) {
    std::string text = "[";
    for (std::size_t i = 0; i < array->size(); ++i) text += (i ? ", " : "") + shown(*array->get(i));
    return text + "]";
  }
  std::ostringstream out;
  node.visit([&out](const auto& value) { out << value; });
  return out.str();
}

std::string dotted(const std::string& prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}

toml::table parse_toml(std::string_view text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError({{source, static_cast<int>(e.source().begin.line), "syntax",
                       std::string(e.description()) + " (allowed: TOML 1.0)"}});
  }
}

std::string describe(const Range& r) {
  return number_text(r.min) + " to " + number_text(r.max) +
         (r.unit.empty() ? "" : " " + std::string(r.unit));
}

std::optional<std::string> TomlReader::override_of(const std::string& key) const {
  for (const std::string& k : override_keys_)
    if (key == k || key.rfind(k + ".", 0) == 0 || k.rfind(key + ".", 0) == 0) return k;
  return std::nullopt;
}

Diagnostic TomlReader::locate(const toml::node* node, const std::string& key,
                              std::string problem) const {
  // Nodes from the file carry their line; values copied in (--set overrides, keys of a base
  // scene) carry none.
  if (node == nullptr || line_of(*node) == 0) {
    if (const std::optional<std::string> k = override_of(key))
      return {"command line", 0, "--set " + *k, std::move(problem)};
    if (node != nullptr && !base_file_.empty())
      return {base_file_ + " (base scene)", 0, key, std::move(problem)};
  }
  return {file_, node ? line_of(*node) : 0, key, std::move(problem)};
}

void TomlReader::error(const toml::node* node, const std::string& key, std::string problem) {
  diagnostics_.push_back(locate(node, key, std::move(problem)));
}

void TomlReader::check_keys(const toml::table& t, const std::string& prefix,
                            std::initializer_list<std::string_view> allowed) {
  for (const auto& [key, node] : t) {
    const std::string_view k = key.str();
    if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
    std::string list, hint;
    for (std::string_view a : allowed) {
      list += (list.empty() ? "" : ", ") + std::string(a);
      if (hint.empty() && edit_distance(k, a) <= 2) hint = "; did you mean " + std::string(a) + "?";
    }
    error(&node, dotted(prefix, k), "unknown key (allowed: " + list + hint + ")");
  }
}

const toml::table& TomlReader::table(const toml::table& t, const std::string& prefix,
                                     std::string_view key) {
  static const toml::table kEmpty;
  const toml::node* node = t.get(key);
  if (node == nullptr) return kEmpty;
  if (const toml::table* sub = node->as_table()) return *sub;
  error(node, dotted(prefix, key),
        shown(*node) + " is not a table (allowed: a [" + dotted(prefix, key) + "] table)");
  return kEmpty;
}

const toml::array* TomlReader::tables(const toml::node* node, const std::string& key) {
  if (node == nullptr) return nullptr;
  const toml::array* array = node->as_array();
  if (array == nullptr || (!array->empty() && !array->is_array_of_tables())) {
    error(node, key, "is not an array of tables (allowed: [[" + key + "]] blocks)");
    return nullptr;
  }
  return array;
}

double TomlReader::number(const toml::table& t, const std::string& prefix, std::string_view key,
                          double fallback, const Range& r) {
  const toml::node* node = t.get(key);
  if (node == nullptr) return fallback;
  const std::optional<double> value = node->is_number() ? node->value<double>() : std::nullopt;
  if (!value) {
    error(node, dotted(prefix, key),
          shown(*node) + " is not a number (allowed: " + describe(r) + ")");
    return fallback;
  }
  if (!(*value >= r.min && *value <= r.max)) {
    error(node, dotted(prefix, key),
          shown(*node) + " is outside the allowed range (allowed: " + describe(r) + ")");
    return fallback;
  }
  return *value;
}

int TomlReader::integer(const toml::table& t, const std::string& prefix, std::string_view key,
                        int fallback, const Range& r) {
  const toml::node* node = t.get(key);
  if (node == nullptr) return fallback;
  const std::optional<std::int64_t> value = node->value_exact<std::int64_t>();
  const double as_double = value ? static_cast<double>(*value) : 0.0;
  if (!value || as_double < r.min || as_double > r.max) {
    error(node, dotted(prefix, key),
          shown(*node) + " is not an integer in the allowed range (allowed: " + describe(r) + ")");
    return fallback;
  }
  return static_cast<int>(*value);
}

bool TomlReader::boolean(const toml::table& t, const std::string& prefix, std::string_view key,
                         bool fallback) {
  const toml::node* node = t.get(key);
  if (node == nullptr) return fallback;
  if (!node->is_boolean()) {
    error(node, dotted(prefix, key), shown(*node) + " is not a boolean (allowed: true, false)");
    return fallback;
  }
  return *node->value<bool>();
}

std::string TomlReader::text(const toml::table& t, const std::string& prefix, std::string_view key,
                             const std::string& fallback) {
  const toml::node* node = t.get(key);
  if (node == nullptr) return fallback;
  if (!node->is_string()) {
    error(node, dotted(prefix, key), shown(*node) + " is not a string (allowed: quoted text)");
    return fallback;
  }
  return *node->value<std::string>();
}

std::string TomlReader::choice(const toml::table& t, const std::string& prefix,
                               std::string_view key, const std::string& fallback,
                               const std::vector<std::string_view>& allowed) {
  const std::string value = text(t, prefix, key, fallback);
  std::string list;
  for (std::string_view a : allowed) {
    if (value == a) return value;
    list += (list.empty() ? "" : ", ") + std::string(a);
  }
  error(t.get(key), dotted(prefix, key),
        "\"" + value + "\" is not allowed (allowed: " + list + ")");
  return fallback;
}

Eigen::Vector3d TomlReader::vector3(const toml::table& t, const std::string& prefix,
                                    std::string_view key, const Eigen::Vector3d& fallback,
                                    const Range& r) {
  const toml::node* node = t.get(key);
  if (node == nullptr) return fallback;
  const toml::array* array = node->as_array();
  const std::string k = dotted(prefix, key);
  if (array == nullptr || array->size() != 3) {
    error(node, k,
          shown(*node) + " is not an array of three numbers (allowed: [x, y, z], each " +
              describe(r) + ")");
    return fallback;
  }
  const std::vector<double> v = numbers(t, prefix, key, {}, r);
  if (v.size() != 3) return fallback;  // an element was rejected (and reported)
  return {v[0], v[1], v[2]};
}

Eigen::Vector3d TomlReader::direction(const toml::table& t, const std::string& prefix,
                                      std::string_view key, const Eigen::Vector3d& fallback,
                                      std::string_view what) {
  const Eigen::Vector3d d = vector3(t, prefix, key, fallback, {-1, 1, "(direction component)"});
  // A unit vector to within round-off (as the resolved scene writes one) is kept bit for bit:
  // normalising it again can move its last bits, and the resolved scene would not read back
  // to itself.
  if (std::abs(d.squaredNorm() - 1) <= 8 * std::numeric_limits<double>::epsilon()) return d;
  if (d.norm() >= 1e-6) return d.normalized();
  error(t.get(key), dotted(prefix, key),
        "is the zero vector (allowed: " + std::string(what) + ", normalised here)");
  return fallback;
}

std::vector<double> TomlReader::numbers(const toml::table& t, const std::string& prefix,
                                        std::string_view key, const std::vector<double>& fallback,
                                        const Range& r) {
  const toml::node* node = t.get(key);
  if (node == nullptr) return fallback;
  const toml::array* array = node->as_array();
  const std::string k = dotted(prefix, key);
  if (array == nullptr) {
    error(node, k,
          shown(*node) + " is not an array of numbers (allowed: [a, b, ...], each " + describe(r) +
              ")");
    return fallback;
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& e = *array->get(i);
    const std::optional<double> value = e.is_number() ? e.value<double>() : std::nullopt;
    if (!value || !(*value >= r.min && *value <= r.max)) {
      error(node, k,
            "element " + std::to_string(i + 1) + " = " + shown(e) +
                " is not a number in the allowed range (allowed: " + describe(r) + ")");
      return fallback;
    }
    out.push_back(*value);
  }
  return out;
}

std::vector<std::string> TomlReader::strings(const toml::table& t, const std::string& prefix,
                                             std::string_view key,
                                             const std::vector<std::string>& fallback) {
  const toml::node* node = t.get(key);
  if (node == nullptr) return fallback;
  const toml::array* array = node->as_array();
  std::vector<std::string> out;
  if (array != nullptr)
    for (const toml::node& e : *array)
      if (e.is_string()) out.push_back(*e.value<std::string>());
  if (array == nullptr || out.size() != array->size()) {
    error(node, dotted(prefix, key),
          shown(*node) + " is not an array of strings (allowed: [\"name\", ...])");
    return fallback;
  }
  return out;
}

void TomlReader::throw_if_any() const {
  if (!diagnostics_.empty()) throw InputError(diagnostics_);
}

}  // namespace occsim::scenes
