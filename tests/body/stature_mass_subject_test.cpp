// A subject from stature and mass (body/stature_mass_subject.h) against Hanavan's composite
// subjects (Table IV), which the rule does not see when it rebuilds one of them: an inner
// composite rebuilt from the other four, and each composite from all five; the requested mass
// at the composites' segment densities; extreme real requests valid, impossible ones refused.
#include <doctest/doctest.h>

#include <map>

#include "body/hanavan_design.h"
#include "body/named_postures.h"
#include "body/stature_mass_subject.h"
#include "body/whole_body.h"
#include "scenes/builtin_subjects.h"
#include "scenes/input_error.h"
#include "tests/test_support.h"

namespace occsim {
namespace {

std::map<std::string, body::Anthropometry> composites() {
  std::map<std::string, body::Anthropometry> c;
  for (const std::string& n : scenes::builtin_subject_names())
    c[n] = scenes::builtin_subject(n)->anthropometry;
  return c;
}

// The acceptance bounds: 3 % on a segment mass, 10 mm on a joint centre.
void check_recovers(const body::Anthropometry& rebuilt, const body::Anthropometry& composite) {
  const body::BodyModel a = body::design_body(rebuilt);
  const body::BodyModel b = body::design_body(composite);
  for (const body::Segment s : body::segments_of(a.kind)) {
    CAPTURE(body::name_of(s));
    CHECK(a.segment(s).mass_kg == doctest::Approx(b.segment(s).mass_kg).epsilon(0.03));
  }
  const auto pa = test::standing_joint_centres_B(a), pb = test::standing_joint_centres_B(b);
  for (const body::Joint j : body::joints_of(a.kind)) {
    CAPTURE(body::name_of(j));
    CHECK((pa.at(j) - pb.at(j)).norm() < 0.010);
  }
}

TEST_CASE("an inner composite is rebuilt from the other four by its stature and mass") {
  const auto all = composites();
  for (const std::string name : {"p25", "p50", "p75"}) {
    CAPTURE(name);
    std::vector<body::Anthropometry> others;
    for (const auto& [n, a] : all)
      if (n != name) others.push_back(a);
    const body::Anthropometry& c = all.at(name);
    check_recovers(body::subject_from_stature_mass(c.stature_m, c.body_mass_kg, others), c);
  }
}

TEST_CASE("every composite is rebuilt from all five by its own stature and mass") {
  const auto all = composites();
  std::vector<body::Anthropometry> five;
  for (const auto& [n, a] : all) five.push_back(a);
  for (const auto& [composite, c] : all) {
    const std::string name = composite;  // a named variable: CAPTURE cannot take a binding
    CAPTURE(name);
    check_recovers(body::subject_from_stature_mass(c.stature_m, c.body_mass_kg, five), c);
  }
}

TEST_CASE("a stature-and-mass subject has the stature, and its solids the mass, requested") {
  std::vector<body::Anthropometry> five;
  for (const auto& [n, a] : composites()) five.push_back(a);
  for (const auto& request :
       std::vector<std::pair<double, double>>{{1.80, 85}, {1.50, 45}, {1.95, 130}, {1.65, 95}}) {
    const double stature = request.first, mass = request.second;
    CAPTURE(stature);
    CAPTURE(mass);
    const body::Anthropometry a = body::subject_from_stature_mass(stature, mass, five);
    CHECK(a.stature_m == doctest::Approx(stature).epsilon(1e-12));
    CHECK(a.body_mass_kg == mass);
    // Barter's segment masses sum to W; the design is feasible (warnings allowed).
    const body::BodyModel m = body::design_body(a);
    CHECK(m.mass_kg == doctest::Approx(mass).epsilon(1e-9));
    for (const body::DimensionProblem& p :
         body::find_problems(a, body::UnitSystem::metre_kilogram)) {
      CAPTURE(p.message);
      CHECK(p.is_warning);
    }
  }
}

TEST_CASE("a heavier subject of one stature is broader, not taller") {
  std::vector<body::Anthropometry> five;
  for (const auto& [n, a] : composites()) five.push_back(a);
  const body::Anthropometry light = body::subject_from_stature_mass(1.80, 70, five);
  const body::Anthropometry heavy = body::subject_from_stature_mass(1.80, 100, five);
  CHECK(heavy.tibiale_height_m == doctest::Approx(light.tibiale_height_m));
  CHECK(heavy.upper_arm_length_m == doctest::Approx(light.upper_arm_length_m));
  // Volumes go nearly as g^2 at one stature: girths by about sqrt(100 / 70) = 1.195.
  CHECK(heavy.thigh_circumference_m / light.thigh_circumference_m ==
        doctest::Approx(std::sqrt(100.0 / 70.0)).epsilon(0.02));
}

TEST_CASE("a request no adult makes is refused with the allowed range") {
  const auto message = [](double stature, double mass) {
    try {
      scenes::stature_mass_subject(stature, mass, "male", {"command line", 0, "--stature-m", ""},
                                   {"command line", 0, "--mass-kg", ""},
                                   {"command line", 0, "--sex", ""});
    } catch (const scenes::InputError& e) {
      return e.diagnostics().front().to_string();
    }
    return std::string("accepted");
  };
  CHECK(message(1.80, 20) ==
        "command line: --mass-kg: 20 kg at 1.8 m is a body-mass index of 6.17 kg/m^2, no living "
        "adult's (allowed 42.1 to 194 kg at this stature: 13 to 60 kg/m^2)");
  CHECK(message(3.0, 80) ==
        "command line: --stature-m: 3 m is no adult's stature (allowed 1.3 "
        "to 2.2 m)");
  CHECK(message(1.80, -5) == "command line: --mass-kg: -5 is not a body mass (allowed > 0 kg)");
  CHECK(message(1.50, 45) == "accepted");
  CHECK(message(1.95, 130) == "accepted");
}

}  // namespace
}  // namespace occsim
