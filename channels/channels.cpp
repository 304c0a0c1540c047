#include "channels/channels.h"

#include "channels/huge_pages.h"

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
  for (std::size_t r = 0; r < rows(); ++r) out.push_back(at(r, static_cast<std::size_t>(c)));
  return out;
}

void Channels::add_columns(
    const std::vector<std::pair<std::string, std::vector<double>>>& columns) {
  const std::size_t n = rows(), width = names.size();
  std::vector<double> widened;
  widened.reserve(n * (width + columns.size()));
  advise_huge_pages(widened.data(), widened.capacity() * sizeof(double));
  for (std::size_t r = 0; r < n; ++r) {
    widened.insert(widened.end(), values.begin() + static_cast<long>(r * width),
                   values.begin() + static_cast<long>((r + 1) * width));
    for (const auto& column : columns) widened.push_back(column.second[r]);
  }
  values = std::move(widened);
  for (const auto& column : columns) names.push_back(column.first);
}

}  // namespace occsim
