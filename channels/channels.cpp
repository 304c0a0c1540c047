#include "channels/channels.h"

#include "channels/huge_pages.h"

#include <cstring>

namespace occsim {

int Channels::column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<double> Channels::column_values(const std::string& name) const {
  const int c = column(name);
  std::vector<double> out;
  if (c < 0) return out;
  out.reserve(rows());
  for (std::size_t r = 0; r < rows(); ++r) out.push_back(at(r, static_cast<std::size_t>(c)));
  return out;
}

void Channels::add_columns(
    const std::vector<std::pair<std::string, std::vector<double>>>& columns) {
  const std::size_t n = rows(), width = names.size(), wide = width + columns.size();
  // Widened in place, back to front (within the capacity a recorder reserved, no new memory): a
  // row moves to a place at or after its own, over rows already moved.
  if (values.capacity() < n * wide) {
    values.reserve(n * wide);
    advise_huge_pages(values.data(), values.capacity() * sizeof(double));
  }
  values.resize(n * wide);
  for (std::size_t r = n; r-- > 0;) {
    std::memmove(&values[r * wide], &values[r * width], width * sizeof(double));
    for (std::size_t c = 0; c < columns.size(); ++c)
      values[r * wide + width + c] = columns[c].second[r];
  }
  for (const auto& column : columns) names.push_back(column.first);
}

}  // namespace occsim
