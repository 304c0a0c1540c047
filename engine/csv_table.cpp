#include "engine/csv_table.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace occsim::engine {

std::vector<std::vector<double>> read_csv_table(const std::string& csv_text,
                                                const std::string& source,
                                                const std::vector<CsvColumn>& columns) {
  std::string header, bounds;
  for (std::size_t j = 0; j < columns.size(); ++j) {
    header += (j ? "," : "") + columns[j].name;
    if (j == 0) continue;
    std::ostringstream b;
    b << ", |" << columns[j].name << "| <= " << columns[j].max_abs;
    bounds += b.str();
  }
  static const char* const kCounts[] = {"no", "one", "two", "three", "four", "five", "six"};
  const std::string count =
      columns.size() < 7 ? kCounts[columns.size()] : std::to_string(columns.size());
  std::vector<std::vector<double>> out(columns.size());
  std::istringstream in(csv_text);
  std::string line;
  int n = 0;
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error(source + ":" + std::to_string(n) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (out[0].empty() && line.find(columns[0].name) != std::string::npos) {
      if (line != header) fail("header \"" + line + "\" (allowed: " + header + ")");
      continue;
    }
    std::istringstream row(line);
    std::vector<double> v(columns.size());
    bool ok = true;
    for (std::size_t j = 0; j < columns.size() && ok; ++j) {
      char comma = ',';
      ok = (j == 0 || (row >> comma && comma == ',')) && row >> v[j] && std::isfinite(v[j]) &&
           (j == 0 || std::abs(v[j]) <= columns[j].max_abs);
    }
    if (!ok || !(row >> std::ws).eof())
      fail("\"" + line + "\" is not a row " + header + " (allowed: " + count + " numbers" + bounds +
           ")");
    if (!out[0].empty() && v[0] <= out[0].back())
      fail("time " + std::to_string(v[0]) + " s does not increase (allowed: increasing times)");
    if (out[0].empty() && v[0] < 0) fail("time is negative (allowed: >= 0 s)");
    for (std::size_t j = 0; j < columns.size(); ++j) out[j].push_back(v[j]);
  }
  if (out[0].size() < 2) fail("fewer than two samples (allowed: a table of at least two rows)");
  return out;
}

}  // namespace occsim::engine
