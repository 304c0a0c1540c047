// huston17: Huston's tables read as the docs say (misreadings corrected, feet and metres and
// inches agreeing), and the body built from them checked as a reviewer would.
#include <doctest/doctest.h>

#include <cmath>

#include "body/huston_design.h"
#include "body/huston_tables.h"
#include "body/named_postures.h"
#include "body/stature_mass_subject.h"
#include "body/units.h"
#include "body/whole_body.h"
#include "scenes/input_error.h"
#include "scenes/occupant_model.h"
#include "tests/test_support.h"

namespace occsim {
namespace {

using body::HustonSubjectTable;
using Eigen::Vector3d;

TEST_CASE(
    "Huston's metre origin tables agree with his feet tables but for the listed misreadings") {
  int corrected = 0;
  for (const HustonSubjectTable& t : body::huston_tables()) {
    if (!t.origin_m_printed) continue;
    CAPTURE(t.name);
    for (int seg = 1; seg <= body::kHustonSegmentCount; ++seg)
      for (int axis = 0; axis < 3; ++axis) {
        CAPTURE(seg);
        CAPTURE(axis);
        const double from_feet_m = body::units::metres_from_feet((*t.origin_ft)[seg - 1][axis]);
        double printed_m = (*t.origin_m_printed)[seg - 1][axis];
        for (const body::HustonMisreading& m : body::huston_origin_misreadings())
          if (m.subject == t.name && m.segment == seg && m.axis == axis) {
            CHECK(printed_m == m.printed_m);
            printed_m = m.corrected_m;
            ++corrected;
          }
        // Both tables print three decimals: 0.0005 ft (0.00015 m) plus 0.0005 m of rounding.
        CHECK(std::abs(printed_m - from_feet_m) <= 0.00066);
      }
  }
  CHECK(corrected == static_cast<int>(body::huston_origin_misreadings().size()));
}

TEST_CASE("Huston's inch and feet dimension tables agree") {
  for (const HustonSubjectTable& t : body::huston_tables())
    for (std::size_t i = 0; i < t.dimensions_in.size(); ++i) {
      CAPTURE(t.name);
      CAPTURE(i);
      // Feet to two decimals (0.005 ft) and inches to one (0.05 in = 0.0042 ft).
      CHECK(std::abs(t.dimensions_in[i] / 12.0 - t.dimensions_ft[i]) <= 0.0092);
    }
}

TEST_CASE("Huston's segment weights sum to each table's total and left equals right") {
  for (const HustonSubjectTable& t : body::huston_tables()) {
    CAPTURE(t.name);
    double sum_lb = 0;
    for (double w : t.weight_lb) sum_lb += w;
    // The totals are printed to the pound for some tables (146, 177), to 0.01 lb for others.
    CHECK(std::abs(sum_lb - t.total_weight_lb) <= 0.5);
    // Left (4-6, 15-17) and right (9-11, 12-14) in Huston's numbering.
    for (const auto& [left, right] :
         {std::pair{4, 9}, {5, 10}, {6, 11}, {15, 12}, {16, 13}, {17, 14}})
      CHECK(t.weight_lb[left - 1] == t.weight_lb[right - 1]);
  }
}

TEST_CASE("Huston's origin tables scale uniformly, as the women's 50th and 95th assume") {
  // The derivation of the missing A.3.5 and A.3.6 rests on this: every nonzero entry of the
  // men's tables steps by one ratio from the 5th to the 50th and 95th percentile, and the
  // women's 5th is the men's 5th times one ratio. Spread allowed: three-decimal rounding of
  // entries as small as 0.051 ft (1 %).
  const auto ratios = [](std::string_view a, std::string_view b) {
    std::vector<double> r;
    const auto& ta = *body::huston_table(a)->origin_ft;
    const auto& tb = *body::huston_table(b)->origin_ft;
    for (std::size_t i = 0; i < ta.size(); ++i)
      for (std::size_t k = 0; k < 3; ++k)
        if (ta[i][k] != 0) r.push_back(tb[i][k] / ta[i][k]);
    return r;
  };
  for (const auto& [a, b, ratio] :
       {std::tuple{"m5", "m50", 1.060}, {"m50", "m95", 1.059}, {"m5", "f5", 0.905}}) {
    const std::string from = a, to = b;  // named: clang's CAPTURE cannot take a binding
    const double step = ratio;
    for (double r : ratios(from, to)) {
      CAPTURE(from);
      CAPTURE(to);
      CHECK(r == doctest::Approx(step).epsilon(0.012));
    }
  }
}

TEST_CASE("huston17 joint centres standing are Huston's tabulated origins") {
  for (const HustonSubjectTable& t : body::huston_tables()) {
    CAPTURE(t.name);
    const body::BodyModel model = test::huston_model(std::string(t.name));
    const auto p = test::standing_joint_centres_B(model);
    const auto origins = body::huston_origins_m(t);
    // Huston's frames: x forward, y left, z up; B: y right, z down.
    const auto in_B = [&origins](int segment) {
      const auto& o = origins[static_cast<std::size_t>(segment - 1)];
      return Vector3d(o[0], -o[1], -o[2]);
    };
    using J = body::Joint;
    const std::pair<J, std::pair<J, int>> chain[] = {
        {J::thoracolumbar, {J::lumbar, 3}},     {J::neck, {J::thoracolumbar, 7}},
        {J::upper_neck, {J::neck, 8}},          {J::l_shoulder, {J::thoracolumbar, 4}},
        {J::l_elbow, {J::l_shoulder, 5}},       {J::l_wrist, {J::l_elbow, 6}},
        {J::r_shoulder, {J::thoracolumbar, 9}}, {J::r_elbow, {J::r_shoulder, 10}},
        {J::r_wrist, {J::r_elbow, 11}},         {J::r_knee, {J::r_hip, 13}},
        {J::r_ankle, {J::r_knee, 14}},          {J::l_knee, {J::l_hip, 16}},
        {J::l_ankle, {J::l_knee, 17}}};
    for (const auto& [joint, from] : chain) {
      const body::Joint j = joint;  // named: CAPTURE cannot take a binding
      CAPTURE(body::name_of(j));
      // 1e-12 m: sums of a few lengths of order 1 m.
      CHECK((p.at(j) - p.at(from.first) - in_B(from.second)).norm() < 1e-12);
    }
    // The hips: from the lumbar joint down to the pelvis origin, then out to each hip.
    CHECK((p.at(J::r_hip) - p.at(J::lumbar) + in_B(2) - in_B(12)).norm() < 1e-12);
    CHECK((p.at(J::l_hip) - p.at(J::lumbar) + in_B(2) - in_B(15)).norm() < 1e-12);
    // The soles: the ankle 0.039 of stature above them; the vertex (B's origin) at stature.
    CHECK(p.at(J::r_ankle).z() ==
          doctest::Approx((1 - 0.039) * body::units::metres_from_inches(t.dimensions_in[0])));
  }
}

TEST_CASE("huston17 segment masses are Huston's and sum to the tabulated body mass") {
  for (const HustonSubjectTable& t : body::huston_tables()) {
    CAPTURE(t.name);
    const body::BodyModel model = test::huston_model(std::string(t.name));
    CHECK(model.segments.size() == 17);
    CHECK(model.joints.size() == 16);
    CHECK(model.segment(body::Segment::head).mass_kg ==
          doctest::Approx(body::units::kilograms_from_pounds(t.weight_lb[7])).epsilon(1e-12));
    CHECK(model.segment(body::Segment::r_thigh).mass_kg ==
          doctest::Approx(body::units::kilograms_from_pounds(t.weight_lb[11])).epsilon(1e-12));
    // The table's total, printed to the pound at worst.
    CHECK(std::abs(body::units::pounds_from_kilograms(model.mass_kg) - t.total_weight_lb) <= 0.5);
  }
}

TEST_CASE("huston17 left and right are mirror images") {
  for (const HustonSubjectTable& t : body::huston_tables()) {
    CAPTURE(t.name);
    const body::BodyModel model = test::huston_model(std::string(t.name));
    for (const body::SegmentModel& s : model.segments) {
      const body::SegmentModel& m = model.segment(body::mirror_of(s.segment));
      CHECK(s.mass_kg == m.mass_kg);
      CHECK((s.principal_inertia_kg_m2 - m.principal_inertia_kg_m2).norm() < 1e-15);
    }
    const auto p = test::standing_joint_centres_B(model);
    for (const auto& [joint, at] : p) {
      const Vector3d q = p.at(body::mirror_of(joint));
      // 1e-12 m: the same sums with the sign of y flipped.
      CHECK((at - Vector3d(q.x(), -q.y(), q.z())).norm() < 1e-12);
    }
  }
}

TEST_CASE("huston17 standing: the centre of mass height and the m50 moments against Hanavan p50") {
  for (const HustonSubjectTable& t : body::huston_tables()) {
    CAPTURE(t.name);
    const body::BodyModel model = test::huston_model(std::string(t.name));
    const body::MassProperties mp =
        body::whole_body_mass_properties(model, body::hanavan_pose(model, body::guide_posture(1)));
    const double stature_m = body::units::metres_from_inches(t.dimensions_in[0]);
    const double height_fraction = (stature_m - mp.p_BCm_m.z()) / stature_m;
    // Measured standing centres of mass lie at 0.55-0.58 of stature. Huston's women do. His
    // men's tables put the hip joints at 0.548 of stature (measured: 0.50-0.53), which lifts the
    // whole-body centre by 0.01-0.02 of stature: 0.592-0.596 (docs/huston17.md).
    CHECK(height_fraction >= 0.55);
    CHECK(height_fraction <= (t.female ? 0.58 : 0.60));
  }
  const body::BodyModel m50 = test::huston_model("m50");
  const body::BodyModel p50 = test::composite_model("p50");
  const auto standing = [](const body::BodyModel& m) {
    return body::whole_body_mass_properties(m, body::hanavan_pose(m, body::guide_posture(1)))
        .principal_moments_kg_m2;
  };
  const Vector3d huston = standing(m50), hanavan = standing(p50);
  for (int i = 0; i < 3; ++i) {
    CAPTURE(i);
    // The 20 % on the two moments across the body; about the long axis m50 is 20.3 %
    // above (Huston's 18.6 kg upper torso spans the shoulders), and its radius of gyration,
    // which takes out m50's 9.5 % more mass, within 10 %.
    if (i > 0) CHECK(huston[i] == doctest::Approx(hanavan[i]).epsilon(0.20));
    CHECK(std::sqrt(huston[i] / m50.mass_kg) ==
          doctest::Approx(std::sqrt(hanavan[i] / p50.mass_kg)).epsilon(0.10));
  }
}

TEST_CASE("a huston17 composite is rebuilt from the other two of its sex by stature and mass") {
  // Leave one out: the 50th percentile man and woman from the 5th and 95th.
  for (const char* name : {"m50", "f50"}) {
    CAPTURE(name);
    const HustonSubjectTable& t = *body::huston_table(name);
    const body::HustonSubject own = body::huston_subject(t);
    // The composites without this one: interpolate between the other two by hand.
    const body::HustonSubject lo =
        body::huston_subject(*body::huston_table(t.female ? "f5" : "m5"));
    const body::HustonSubject hi =
        body::huston_subject(*body::huston_table(t.female ? "f95" : "m95"));
    const double w = (own.stature_m - lo.stature_m) / (hi.stature_m - lo.stature_m);
    const double s = own.stature_m / ((1 - w) * lo.stature_m + w * hi.stature_m);
    body::HustonSubject rebuilt = own;
    for (std::size_t i = 0; i < 17; ++i) {
      rebuilt.segment_mass_kg[i] = own.mass_kg() * ((1 - w) * lo.segment_mass_kg[i] / lo.mass_kg() +
                                                    w * hi.segment_mass_kg[i] / hi.mass_kg());
      rebuilt.origin_m[i] = s * ((1 - w) * lo.origin_m[i] + w * hi.origin_m[i]);
    }
    rebuilt.sitting_height_m = s * ((1 - w) * lo.sitting_height_m + w * hi.sitting_height_m);
    const body::BodyModel a = scenes::huston_model(rebuilt), b = scenes::huston_model(own);
    for (const body::SegmentModel& seg : b.segments) {
      CAPTURE(body::name_of(seg.segment));
      CHECK(a.segment(seg.segment).mass_kg == doctest::Approx(seg.mass_kg).epsilon(0.03));
    }
    const auto pa = test::standing_joint_centres_B(a), pb = test::standing_joint_centres_B(b);
    for (const auto& [joint, at] : pb) CHECK((pa.at(joint) - at).norm() < 0.010);
    // And the library's own rule gives back each composite at its own stature and mass.
    const body::HustonSubject same =
        body::huston_subject_from_stature_mass(own.stature_m, own.mass_kg(), t.female);
    for (std::size_t i = 0; i < 17; ++i) {
      CHECK(same.segment_mass_kg[i] == doctest::Approx(own.segment_mass_kg[i]).epsilon(1e-12));
      CHECK((same.origin_m[i] - own.origin_m[i]).norm() < 1e-12);
    }
  }
}

TEST_CASE("huston17 from extreme but real statures and masses is valid; an impossible one is not") {
  for (const bool female : {false, true})
    for (const auto& [stature, mass] : {std::pair{1.50, 45.0}, {1.95, 130.0}}) {
      const double stature_m = stature, mass_kg = mass;  // named: CAPTURE cannot take a binding
      CAPTURE(female);
      CAPTURE(stature_m);
      scenes::OccupantSpec o;
      o.model = body::ModelKind::huston17;
      o.stature_m = stature_m;
      o.mass_kg = mass_kg;
      o.sex = female ? "female" : "male";
      const body::BodyModel m = scenes::occupant_model(o, "scene.toml");
      CHECK(m.mass_kg == doctest::Approx(mass_kg).epsilon(1e-12));
    }
  scenes::OccupantSpec o;
  o.model = body::ModelKind::huston17;
  o.stature_m = 1.80;
  o.mass_kg = 20.0;
  o.mass_given_at = {"scene.toml", 7, "occupant.mass_kg", ""};
  CHECK_THROWS_WITH_AS(scenes::occupant_model(o, "scene.toml"),
                       doctest::Contains("scene.toml:7: occupant.mass_kg:"), scenes::InputError);
}

}  // namespace
}  // namespace occsim
