// The segment design: masses, symmetry, published segment properties and the validity checks.
#include "body/body_model.h"

#include <doctest/doctest.h>

#include <map>
#include <string>

#include "body/hanavan_design.h"
#include "body/named_postures.h"
#include "body/units.h"
#include "body/whole_body.h"
#include "scenes/builtin_subjects.h"
#include "tests/test_support.h"

using namespace occsim;
using body::Segment;

TEST_CASE("Segment masses sum to the body weight") {
  for (const std::string& name : scenes::builtin_subject_names()) {
    const body::BodyModel model = test::composite_model(name);
    double sum = 0;
    for (const body::SegmentModel& s : model.segments) sum += s.mass_kg;
    CAPTURE(name);
    CHECK(sum == doctest::Approx(model.anthropometry.body_mass_kg).epsilon(1e-14));
    // The head is .079 W, uncorrected (Eq. 2e).
    CHECK(model.segment(Segment::head).mass_kg ==
          doctest::Approx(0.079 * model.anthropometry.body_mass_kg).epsilon(1e-15));
  }
}

TEST_CASE("Torso density ratio is Dempster's 1.01 / .92") {
  const body::BodyModel model = test::composite_model("p50");
  CHECK(model.segment(Segment::lower_torso).specific_gravity /
            model.segment(Segment::upper_torso).specific_gravity ==
        doctest::Approx(1.01 / 0.92).epsilon(1e-13));
}

TEST_CASE("Left and right segments are mirror images") {
  const body::BodyModel model = test::composite_model("p75");
  for (Segment s : body::segments_of(model.kind)) {
    const Segment m = body::mirror_of(s);
    CHECK(model.segment(s).mass_kg == model.segment(m).mass_kg);
    CHECK(model.segment(s).principal_inertia_kg_m2 == model.segment(m).principal_inertia_kg_m2);
  }
  for (int position = 1; position <= body::kGuidePositionCount; ++position) {
    const body::BodyPose pose = body::hanavan_pose(model, body::guide_posture(position));
    for (Segment s : body::segments_of(model.kind)) {
      const Eigen::Vector3d p = pose[body::index_of(s)].p_BScm_m;
      const Eigen::Vector3d q = pose[body::index_of(body::mirror_of(s))].p_BScm_m;
      CAPTURE(position);
      CAPTURE(body::name_of(s));
      // 1e-12 m: mirrored sums of the same terms, equal to rounding.
      CHECK((p - Eigen::Vector3d(q.x(), -q.y(), q.z())).norm() < 1e-12);
    }
  }
}

TEST_CASE("Segment centres of mass fall within Hanavan's Table II range") {
  // Table II: distance of the centre of gravity from the upper end in % of segment length, model
  // HIGH and LOW over his 66 subjects. The composite subjects lie inside that population.
  const std::map<Segment, std::pair<double, double>> table_ii = {
      {Segment::r_upper_arm, {44.6, 49.6}},
      {Segment::r_forearm, {39.8, 45.0}},
      {Segment::r_thigh, {42.0, 45.3}},
      {Segment::r_shank, {39.8, 47.6}}};
  for (const std::string& name : scenes::builtin_subject_names()) {
    const body::BodyModel model = test::composite_model(name);
    for (const auto& [segment_in_table, range] : table_ii) {
      const Segment segment = segment_in_table;  // a named variable: CAPTURE cannot take a binding
      const body::SegmentModel& s = model.segment(segment);
      const double percent = 100 * s.com_from_proximal_end_m / body::axial_length_m(s.solid);
      CAPTURE(name);
      CAPTURE(body::name_of(segment));
      CHECK(percent >= range.first);
      CHECK(percent <= range.second);
    }
  }
}

TEST_CASE("Segment specific gravities of the median and larger composites fall within Table III") {
  // Table III, model LOW and HIGH over Hanavan's 66 subjects. A composite subject is not a real
  // body: p5 and p25 combine small-percentile breadths with the regression's torso mass and come
  // out denser than any of the 66 (upper torso 1.17 and 1.08), so they are not checked here.
  const std::map<Segment, std::pair<double, double>> table_iii = {
      {Segment::head, {0.90, 1.47}},        {Segment::upper_torso, {0.72, 1.00}},
      {Segment::lower_torso, {0.80, 1.10}}, {Segment::r_hand, {1.02, 1.72}},
      {Segment::r_upper_arm, {0.79, 1.22}}, {Segment::r_forearm, {1.04, 1.56}},
      {Segment::r_thigh, {0.88, 1.32}},     {Segment::r_shank, {0.83, 1.44}},
      {Segment::r_foot, {1.12, 2.14}}};
  for (const std::string name : {"p50", "p75", "p95"}) {
    const body::BodyModel model = test::composite_model(name);
    for (const auto& [segment_in_table, range] : table_iii) {
      const Segment segment = segment_in_table;  // a named variable: CAPTURE cannot take a binding
      const double sg = model.segment(segment).specific_gravity;
      CAPTURE(name);
      CAPTURE(body::name_of(segment));
      // Table III rounds to two decimals: allow half a unit of the last digit.
      CHECK(sg >= range.first - 0.005);
      CHECK(sg <= range.second + 0.005);
    }
  }
}

TEST_CASE("Joint pivots sit at the subject's landmarks in the standing posture") {
  // Standing, Hanavan's hinges fall on measured heights (z from the top of the head): shoulder
  // R6 below the acromion, elbow UPARL and wrist FOARL further down, hip at the trochanter,
  // knee at tibiale, ankle at sphyrion; the neck at the acromion and the lumbar joint at
  // substernale (occsim's definitions).
  const body::BodyModel model = test::composite_model("p50");
  const body::Anthropometry& a = model.anthropometry;
  const body::BodyPose pose = body::hanavan_pose(model, body::guide_posture(1));
  const double r6 = a.axillary_arm_circumference_m / (2 * body::units::kPi);
  const double r10 = a.thigh_circumference_m / (2 * body::units::kPi);
  const double shoulder_y = 0.5 * a.chest_breadth_m + r6;
  const double shoulder_z = a.stature_m - a.shoulder_height_m + r6;
  const double arm_z = a.stature_m - a.shoulder_height_m;
  const double hip_y = 0.5 * a.hip_breadth_m - r10;
  const std::map<body::Joint, Eigen::Vector3d> expected = {
      {body::Joint::lumbar, {0, 0, a.stature_m - a.substernale_height_m}},
      {body::Joint::neck, {0, 0, a.stature_m - a.shoulder_height_m}},
      {body::Joint::r_shoulder, {0, shoulder_y, shoulder_z}},
      {body::Joint::l_shoulder, {0, -shoulder_y, shoulder_z}},
      {body::Joint::r_elbow, {0, shoulder_y, arm_z + a.upper_arm_length_m}},
      {body::Joint::r_wrist, {0, shoulder_y, arm_z + a.upper_arm_length_m + a.forearm_length_m}},
      {body::Joint::r_hip, {0, hip_y, a.stature_m - a.trochanteric_height_m}},
      {body::Joint::l_hip, {0, -hip_y, a.stature_m - a.trochanteric_height_m}},
      {body::Joint::r_knee, {0, hip_y, a.stature_m - a.tibiale_height_m}},
      {body::Joint::r_ankle, {0, hip_y, a.stature_m - a.sphyrion_height_m}},
      {body::Joint::l_ankle, {0, -hip_y, a.stature_m - a.sphyrion_height_m}}};
  for (const auto& [joint_in_table, p_B_expected] : expected) {
    const body::Joint joint = joint_in_table;  // a named variable: CAPTURE cannot take a binding
    const body::JointModel& jm = model.joint(joint);
    const body::SegmentPose& parent = pose[body::index_of(jm.parent)];
    const body::SegmentPose& child = pose[body::index_of(jm.child)];
    CAPTURE(body::name_of(joint));
    // 1e-12 m: sums of a few lengths of order 1 m.
    CHECK((parent.p_BScm_m + parent.R_BS * jm.pivot_in_parent_m - p_B_expected).norm() < 1e-12);
    CHECK((child.p_BScm_m + child.R_BS * jm.pivot_in_child_m - p_B_expected).norm() < 1e-12);
  }
}

TEST_CASE("Body model validity checks name the failing segment") {
  body::BodyModel model = test::composite_model("p50");
  CHECK_NOTHROW(body::check_body_model(model));

  body::BodyModel negative_mass = model;
  negative_mass.segments[body::index_of(Segment::r_forearm)].mass_kg = -1;
  CHECK_THROWS_WITH_AS(body::check_body_model(negative_mass),
                       "segment r_forearm: mass -1.000000 kg is not positive",
                       body::BodyModelError);

  body::BodyModel impossible_inertia = model;
  impossible_inertia.segments[body::index_of(Segment::head)].principal_inertia_kg_m2 = {1, 1, 3};
  CHECK_THROWS_WITH_AS(body::check_body_model(impossible_inertia),
                       "segment head: principal inertia (1, 1, 3) kg*m^2 violates the triangle "
                       "inequality",
                       body::BodyModelError);

  body::BodyModel not_finite = model;
  not_finite.joints[body::index_of(body::Joint::neck)].pivot_in_child_m.x() = std::nan("");
  CHECK_THROWS_WITH_AS(body::check_body_model(not_finite), "joint neck: pivot is not finite",
                       body::BodyModelError);
}

TEST_CASE("Designing an impossible body fails with the dimension named") {
  body::Anthropometry a = scenes::builtin_subject("p50")->anthropometry;
  a.tibiale_height_m = 0.5 * a.sphyrion_height_m;
  CHECK_THROWS_AS(body::design_body(a), body::BodyModelError);
  try {
    body::design_body(a);
  } catch (const body::BodyModelError& e) {
    CHECK(std::string(e.what()).find("SPHYH") != std::string::npos);
  }
}
