#include "engine/channels.h"

namespace occsim::engine {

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

void Channels::add_column(const std::string& name, const std::vector<double>& column_values) {
  const std::size_t n = rows(), width = names.size();
  std::vector<double> widened;
  widened.reserve(n * (width + 1));
  for (std::size_t r = 0; r < n; ++r) {
    widened.insert(widened.end(), values.begin() + static_cast<long>(r * width),
                   values.begin() + static_cast<long>((r + 1) * width));
    widened.push_back(column_values[r]);
  }
  values = std::move(widened);
  names.push_back(name);
}

}  // namespace occsim::engine
