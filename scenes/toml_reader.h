// Checked reading of TOML tables: typed values with ranges and units, defaults for absent keys,
// unknown keys, and every problem collected as a Diagnostic naming file, line and dotted key.
//
// Values that came from the command line (--set overrides, whose keys the reader is told) are
// reported as "command line: --set KEY: problem".
#pragma once

#include <toml++/toml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scenes/input_error.h"

namespace occsim::scenes {

// Returns the 1-based line of a node (0 if it has none).
int line_of(const toml::node& node);

// Returns a value's TOML text as the user wrote it, for messages.
std::string shown(const toml::node& node);

// An allowed closed interval with its unit, for checks and messages.
struct Range {
  double min;
  double max;
  std::string_view unit;
};

class TomlReader {
 public:
  // `file` names the input in messages.
  explicit TomlReader(std::string file) : file_(std::move(file)) {}
  // Declares the dotted keys that --set overrides put into the table.
  void set_override_keys(std::vector<std::string> keys) { override_keys_ = std::move(keys); }
  // Declares the base scene whose keys were merged in (reported by file, without a line).
  void set_base_file(std::string file) { base_file_ = std::move(file); }
  // Returns the --set override that set `key` (or a table above it), or nothing.
  std::optional<std::string> override_of(const std::string& key) const;

  // Returns the diagnostic for a problem with the value `node` (nullptr: the key is absent) of
  // dotted key `key`: this file and the node's line, the --set override or the base scene.
  Diagnostic locate(const toml::node* node, const std::string& key, std::string problem) const;
  // Records a problem with the value `node` (nullptr: the key is absent) of dotted key `key`.
  void error(const toml::node* node, const std::string& key, std::string problem);
  // Reports every key of `t` not in `allowed`; `prefix` is t's dotted key ("" for the root).
  void check_keys(const toml::table& t, const std::string& prefix,
                  std::initializer_list<std::string_view> allowed);
  // Returns the sub-table `key` of `t`, an empty table if absent (and reports a non-table).
  const toml::table& table(const toml::table& t, const std::string& prefix, std::string_view key);
  // Returns the array of tables `node` (dotted key `key`), nullptr if absent; reports a value
  // that is not one ([[key]] blocks; an empty array is allowed).
  const toml::array* tables(const toml::node* node, const std::string& key);
  // Returns the number at `key`, `fallback` if absent; reports non-numbers and values outside r.
  double number(const toml::table& t, const std::string& prefix, std::string_view key,
                double fallback, const Range& r);
  // Returns the integer at `key`, `fallback` if absent; reports non-integers and values outside r.
  int integer(const toml::table& t, const std::string& prefix, std::string_view key, int fallback,
              const Range& r);
  // Returns the boolean at `key`, `fallback` if absent.
  bool boolean(const toml::table& t, const std::string& prefix, std::string_view key,
               bool fallback);
  // Returns the string at `key`, `fallback` if absent.
  std::string text(const toml::table& t, const std::string& prefix, std::string_view key,
                   const std::string& fallback);
  // Returns the string at `key` if it is one of `allowed`, `fallback` if absent.
  std::string choice(const toml::table& t, const std::string& prefix, std::string_view key,
                     const std::string& fallback, const std::vector<std::string_view>& allowed);
  // Returns the array of three numbers at `key`, `fallback` if absent, each within r.
  Eigen::Vector3d vector3(const toml::table& t, const std::string& prefix, std::string_view key,
                          const Eigen::Vector3d& fallback, const Range& r);
  // Returns the direction at `key` normalised, `fallback` (a unit vector) if absent; components
  // within -1..1; a zero vector is reported (`what` says what the direction is) and gives
  // `fallback`.
  Eigen::Vector3d direction(const toml::table& t, const std::string& prefix, std::string_view key,
                            const Eigen::Vector3d& fallback, std::string_view what);
  // Returns the array of numbers at `key` (each within r), `fallback` if absent.
  std::vector<double> numbers(const toml::table& t, const std::string& prefix, std::string_view key,
                              const std::vector<double>& fallback, const Range& r);
  // Returns the array of strings at `key`, `fallback` if absent.
  std::vector<std::string> strings(const toml::table& t, const std::string& prefix,
                                   std::string_view key, const std::vector<std::string>& fallback);

  // Returns the problems found so far.
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  // Throws InputError if any problem was found.
  void throw_if_any() const;

 private:
  std::string file_;
  std::vector<std::string> override_keys_;
  std::string base_file_;
  std::vector<Diagnostic> diagnostics_;
};

// Returns the TOML document in text (`source` names it); throws InputError
// "SOURCE:LINE: syntax: PROBLEM (allowed: TOML 1.0)" if it is not one.
toml::table parse_toml(std::string_view text, const std::string& source);

// Returns the dotted key of `key` below `prefix`.
std::string dotted(const std::string& prefix, std::string_view key);

// Returns a number as a message shows it: up to 15 significant digits, no trailing noise.
std::string number_text(double x);

// Returns "lo to hi unit" for messages.
std::string describe(const Range& r);

}  // namespace occsim::scenes
