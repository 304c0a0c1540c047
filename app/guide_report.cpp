#include "app/guide_report.h"

#include <cstdio>

#include "app/number_format.h"
#include "body/named_postures.h"

namespace occsim::app {
namespace {

void write_text(const std::vector<body::GuideRow>& rows, std::ostream& out) {
  out << "Design guide (Hanavan 1964, Table IV): X from the back plane and Z from the top of the "
         "head in inches,\ninertia in slug*ft^2 about the centre of gravity, THETA in degrees. "
         "All positions are symmetric (IXY = IYZ = 0).\n";
  int position = 0;
  for (const body::GuideRow& r : rows) {
    if (r.position != position) {
      position = r.position;
      out << "\nPOSITION " << position << ": " << body::guide_posture(position).description << '\n'
          << "   %      X     Z    IXX    IYY    IZZ    IXZ  THETA   PIXX   PIYY   PIZZ\n";
    }
    const body::TableIvEntry& e = r.entry;
    char line[160];
    std::snprintf(line, sizeof line, "  %2d %6s %5s %6s %6s %6s %6s %6s %6s %6s %6s\n",
                  r.percentile, fixed(e.x_in, 2).c_str(), fixed(e.z_in, 1).c_str(),
                  fixed(e.ixx_slug_ft2, 2).c_str(), fixed(e.iyy_slug_ft2, 2).c_str(),
                  fixed(e.izz_slug_ft2, 2).c_str(), fixed(e.ixz_slug_ft2, 2).c_str(),
                  fixed(e.theta_deg, 1).c_str(), fixed(e.pixx_slug_ft2, 2).c_str(),
                  fixed(e.piyy_slug_ft2, 2).c_str(), fixed(e.pizz_slug_ft2, 2).c_str());
    out << line;
  }
}

void write_csv(const std::vector<body::GuideRow>& rows, std::ostream& out) {
  out << kGuideCsvHeader << '\n';
  for (const body::GuideRow& r : rows) {
    const body::TableIvEntry& e = r.entry;
    out << r.position << ',' << r.percentile;
    for (double v : {e.x_in, e.z_in, e.ixx_slug_ft2, e.iyy_slug_ft2, e.izz_slug_ft2, e.ixz_slug_ft2,
                     e.theta_deg, e.pixx_slug_ft2, e.piyy_slug_ft2, e.pizz_slug_ft2})
      out << ',' << fixed(v, 6);
    out << '\n';
  }
}

}  // namespace

void write_guide(const std::vector<body::GuideRow>& rows, GuideFormat format, std::ostream& out) {
  if (format == GuideFormat::csv) return write_csv(rows, out);
  write_text(rows, out);
}

}  // namespace occsim::app
