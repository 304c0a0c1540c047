// The design guide against Hanavan's published Table IV (positions 1-6 of the seed copy).
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "body/table_iv.h"
#include "scenes/builtin_subjects.h"
#include "tests/test_support.h"

using namespace occsim;

namespace {

std::vector<body::GuideRow> composite_guide() {
  std::vector<body::GuideSubject> subjects;
  for (const std::string& name : scenes::builtin_subject_names())
    subjects.push_back({scenes::percentile_of(name), scenes::builtin_subject(name)->anthropometry});
  return body::design_guide(subjects);
}

// Decimals printed in a Table IV cell ("3.16" -> 2, "0." -> 0).
int printed_decimals(const std::string& cell) {
  const auto dot = cell.find('.');
  return dot == std::string::npos ? 0 : static_cast<int>(cell.size() - dot - 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

double field(const body::TableIvEntry& e, int column) {
  const double values[] = {e.x_in,          e.z_in,         e.ixx_slug_ft2, e.iyy_slug_ft2,
                           e.izz_slug_ft2,  e.ixz_slug_ft2, e.theta_deg,    e.pixx_slug_ft2,
                           e.piyy_slug_ft2, e.pizz_slug_ft2};
  return values[column];
}

}  // namespace

TEST_CASE("Design guide reproduces every printed value of Table IV positions 1-6") {
  const std::vector<body::GuideRow> guide = composite_guide();
  REQUIRE(guide.size() == 31 * 5);
  std::map<std::pair<int, int>, body::TableIvEntry> computed;
  for (const body::GuideRow& r : guide) computed[{r.position, r.percentile}] = r.entry;

  // The two cells of the seed copy that disagree with their rows and neighbours: printed value
  // and the value the rest of the table implies (see assets/reference/README.md).
  const std::map<std::tuple<int, int, std::string>, double> misprints = {{{4, 25, "ixx"}, 2.86},
                                                                         {{6, 5, "z_in"}, 27.6}};

  std::istringstream table(
      occsim::test::read_source_file("assets/reference/hanavan_table_iv_positions_1_6.csv"));
  std::string line;
  std::getline(table, line);
  const std::vector<std::string> header = split(line);
  int cells_checked = 0;
  while (std::getline(table, line)) {
    const std::vector<std::string> cells = split(line);
    const int position = std::stoi(cells[0]);
    const int percentile = std::stoi(cells[1]);
    const body::TableIvEntry& e = computed.at({position, percentile});
    for (int column = 0; column < 10; ++column) {
      const std::string& cell = cells[column + 2];
      const std::string& name = header[column + 2];
      double printed = std::stod(cell);
      int decimals = printed_decimals(cell);
      CAPTURE(position);
      CAPTURE(percentile);
      CAPTURE(name);
      CAPTURE(cell);
      const auto misprint = misprints.find({position, percentile, name});
      if (misprint != misprints.end()) {
        // The printed digit is off by more than its rounding; the implied value is matched.
        CHECK(std::abs(field(e, column) - printed) > 0.05);
        printed = misprint->second;
      }
      const double value = field(e, column);
      if (decimals == 0) {
        // "0." and "-0.": the symmetric positions, where Ixz and theta vanish identically.
        CHECK(std::abs(value) < 1e-9);
      } else {
        // Within half a unit of the last printed digit; 1e-9 absorbs binary rounding at a tie.
        CHECK(std::abs(value - printed) <= 0.5 * std::pow(10.0, -decimals) + 1e-9);
      }
      ++cells_checked;
    }
  }
  CHECK(cells_checked == 6 * 5 * 10);
}

TEST_CASE("Eigen's principal axes agree with Hanavan's closed-form angle PSI") {
  // GUIDE's MODMOM: PSI = atan(-2 Ixz / (Ixx - Izz)) / 2 and the rotated moments, swapped with
  // PSI + 90 deg when PIXX < PIZZ; an independent path to the same numbers.
  for (const body::GuideRow& r : composite_guide()) {
    const body::TableIvEntry& e = r.entry;
    double psi = 0.5 * std::atan(-2 * e.ixz_slug_ft2 / (e.ixx_slug_ft2 - e.izz_slug_ft2));
    const double c = std::cos(psi), s = std::sin(psi);
    double pixx = e.ixx_slug_ft2 * c * c + e.izz_slug_ft2 * s * s - 2 * e.ixz_slug_ft2 * s * c;
    double pizz = e.ixx_slug_ft2 * s * s + e.izz_slug_ft2 * c * c + 2 * e.ixz_slug_ft2 * s * c;
    double psi_deg = psi * 180 / 3.14159265358979323846;
    if (pixx < pizz) {
      std::swap(pixx, pizz);
      psi_deg += 90;
    }
    CAPTURE(r.position);
    CAPTURE(r.percentile);
    // 1e-9: both are exact to rounding; the angle is well conditioned except at Ixx = Izz with
    // Ixz = 0, which no guide position has.
    CHECK(e.pixx_slug_ft2 == doctest::Approx(pixx).epsilon(1e-9));
    CHECK(e.pizz_slug_ft2 == doctest::Approx(pizz).epsilon(1e-9));
    CHECK(e.piyy_slug_ft2 == doctest::Approx(e.iyy_slug_ft2).epsilon(1e-9));
    CHECK(std::abs(e.theta_deg - psi_deg) < 1e-6);
  }
}
