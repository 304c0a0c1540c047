// Anthropometry files: unit systems, built-in subjects and warnings.
#include "scenes/anthropometry_file.h"

#include <doctest/doctest.h>

#include "body/units.h"
#include "scenes/builtin_subjects.h"
#include "tests/test_support.h"

using namespace occsim;

namespace {

// Returns p50's file rewritten in metres and kilograms.
std::string p50_in_metres() {
  const body::Anthropometry a = scenes::builtin_subject("p50")->anthropometry;
  std::string text = "units = \"m_kg\"\n";
  for (const body::DimensionInfo& d : body::dimensions())
    text += std::string(d.symbol) + " = " + std::to_string(a.*d.field) + "\n";
  return text;
}

}  // namespace

TEST_CASE("Built-in subjects are Table IV's five composites with the errata applied") {
  CHECK(scenes::builtin_subject_names() ==
        std::vector<std::string>{"p5", "p25", "p50", "p75", "p95"});
  const auto p75 = scenes::builtin_subject("p75");
  REQUIRE(p75.has_value());
  CHECK(p75->units == body::UnitSystem::inch_pound);
  // Errata (January 1965): 75th-percentile WAISB is 11.2 in, not 10.2.
  CHECK(p75->anthropometry.waist_breadth_m ==
        doctest::Approx(body::units::metres_from_inches(11.2)));
  // 95th-percentile weight 200.8 lb (the seed copy's 200.3 is a misread digit).
  CHECK(scenes::builtin_subject("p95")->anthropometry.body_mass_kg ==
        doctest::Approx(body::units::kilograms_from_pounds(200.8)));
  CHECK(scenes::builtin_subject("p50")->warnings.empty());
  CHECK_FALSE(scenes::builtin_subject("p99").has_value());
}

TEST_CASE("Inch-pound and metre-kilogram files describe the same subject") {
  const scenes::AnthropometryFile metric =
      scenes::parse_anthropometry(p50_in_metres(), "p50_m.toml");
  const body::Anthropometry& a = metric.anthropometry;
  // Keep the built-in subject alive: a reference into a returned temporary would dangle
  // (AddressSanitizer's stack-use-after-scope found it).
  const std::optional<scenes::AnthropometryFile> builtin = scenes::builtin_subject("p50");
  const body::Anthropometry& b = builtin->anthropometry;
  for (const body::DimensionInfo& d : body::dimensions())
    // std::to_string keeps 6 decimals: 5e-7 m or kg of rounding.
    CHECK(a.*d.field == doctest::Approx(b.*d.field).epsilon(1e-5));
  CHECK(metric.name == "p50_m.toml");
}

TEST_CASE("A weight outside Barter's range is a warning, not an error") {
  std::string text = occsim::test::read_source_file("assets/subjects/p50.toml");
  const std::string w = "W     = 161.9";
  REQUIRE(text.find(w) != std::string::npos);
  text.replace(text.find(w), w.size(), "W     = 110");
  const scenes::AnthropometryFile f = scenes::parse_anthropometry(text, "light.toml");
  REQUIRE(f.warnings.size() == 1);
  CHECK(f.warnings[0].to_string() ==
        "light.toml:6: W: 110 lb is outside the range of Barter's regressions (120 lb to 240 lb): "
        "segment masses are extrapolated (warning)");
}
