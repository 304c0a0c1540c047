// `occsim guide` output: Hanavan's design guide (Table IV) for the five composite subjects.
#pragma once

#include <ostream>
#include <vector>

#include "body/table_iv.h"

namespace occsim::app {

enum class GuideFormat { text, csv };

// The CSV header, exactly as documented: Table IV's columns in its units.
inline constexpr const char* kGuideCsvHeader =
    "position,percentile,x_in,z_in,ixx,iyy,izz,ixz,theta_deg,pixx,piyy,pizz";

// Writes the guide rows in the format: text mimics Table IV's layout and rounding, CSV carries
// full precision.
void write_guide(const std::vector<body::GuideRow>& rows, GuideFormat format, std::ostream& out);

}  // namespace occsim::app
