// A time history: named channels (units in the names) sampled at common instants.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace occsim {

struct Channels {
  std::vector<std::string> names;  // first is "time_s"
  std::vector<double> values;      // row-major: values[row * names.size() + column]

  // Returns the number of samples.
  std::size_t rows() const { return names.empty() ? 0 : values.size() / names.size(); }
  // Returns the value of a column at a row.
  double at(std::size_t row, std::size_t column) const {
    return values[row * names.size() + column];
  }
  // Returns the index of the named column, or -1.
  int column(const std::string& name) const;
  // Returns the named column's values (empty if there is no such column).
  std::vector<double> column_values(const std::string& name) const;
  // Appends columns (one value per row each), widening the table in place (in new memory only
  // beyond its capacity).
  void add_columns(const std::vector<std::pair<std::string, std::vector<double>>>& columns);
};

}  // namespace occsim
