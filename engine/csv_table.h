// A numeric CSV table: an optional header line naming the columns exactly, then rows of finite
// numbers, the first column (time) not negative and strictly increasing, each column within its
// bound |v| <= max_abs; blank lines, a trailing CR and # comments are skipped. Pulse tables
// (time_s,accel_g) and prescribed motions (time_s,x_mm,z_mm,rot_y_deg) are such tables.
#pragma once

#include <string>
#include <vector>

namespace occsim::engine {

struct CsvColumn {
  std::string name;  // as in the header
  double max_abs;    // the largest magnitude a value may have
};

// Returns the table's columns (one vector per column, the header's order), at least two rows;
// throws std::runtime_error "SOURCE:LINE: problem (allowed: ...)" for anything else.
std::vector<std::vector<double>> read_csv_table(const std::string& csv_text,
                                                const std::string& source,
                                                const std::vector<CsvColumn>& columns);

}  // namespace occsim::engine
