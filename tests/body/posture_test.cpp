// Hanavan's posture angles and the named positions.
#include "body/posture.h"

#include <doctest/doctest.h>

#include <Eigen/LU>

#include "body/named_postures.h"
#include "body/units.h"
#include "tests/test_support.h"

using namespace occsim::body;

TEST_CASE("Segment axis follows Hanavan's elevation and azimuth convention") {
  const auto axis = [](double e, double a) {
    return long_axis_in_body({units::radians_from_degrees(e), units::radians_from_degrees(a)});
  };
  // 1e-15: sines and cosines of multiples of 90 degrees.
  CHECK((axis(0, 0) - Eigen::Vector3d(0, 0, 1)).norm() < 1e-15);      // hanging down
  CHECK((axis(90, 0) - Eigen::Vector3d(0, 1, 0)).norm() < 1e-15);     // to the right
  CHECK((axis(90, 90) - Eigen::Vector3d(1, 0, 0)).norm() < 1e-15);    // forward
  CHECK((axis(180, 0) - Eigen::Vector3d(0, 0, -1)).norm() < 1e-15);   // overhead
  CHECK((axis(90, -90) - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-15);  // backward (kneeling)
}

TEST_CASE("Segment rotation is proper and carries the long axis in its third column") {
  for (double e : {0.0, 12.0, 80.0, 135.0, -90.0})
    for (double a : {0.0, 90.0, -90.0, 180.0}) {
      const SegmentDirection d{units::radians_from_degrees(e), units::radians_from_degrees(a)};
      const Eigen::Matrix3d r = rotation_body_from_segment(d);
      CHECK((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-15);
      CHECK(r.determinant() == doctest::Approx(1.0).epsilon(1e-15));
      CHECK((r.col(2) - long_axis_in_body(d)).norm() < 1e-15);
    }
}

TEST_CASE("Guide positions combine six upper-body and five lower-body configurations") {
  // Position 5(K-1)+KK: position 19 = arms extended in front (K = 4), legs forward (KK = 4).
  const Posture p = guide_posture(19);
  CHECK(p.description == "arms extended in front of body; sitting, legs extended forward");
  CHECK(p.direction(Segment::r_upper_arm).elevation_rad == doctest::Approx(units::kPi / 2));
  CHECK(p.direction(Segment::r_upper_arm).azimuth_rad == doctest::Approx(units::kPi / 2));
  CHECK(p.direction(Segment::l_foot).elevation_rad == doctest::Approx(units::kPi));
  // Head and torso never move.
  for (int position = 1; position <= kGuidePositionCount; ++position)
    for (Segment s : {Segment::head, Segment::upper_torso, Segment::lower_torso}) {
      CHECK(guide_posture(position).direction(s).elevation_rad == 0);
      CHECK(guide_posture(position).direction(s).azimuth_rad == 0);
    }
  CHECK_THROWS_AS(guide_posture(32), std::invalid_argument);
}

TEST_CASE("Mercury position uses the 80 degree angles of Appendix D") {
  // Back-thigh angle 100 deg and thigh-leg angle 112 deg (Appendix D, position 7).
  const Posture p = guide_posture(31);
  const double thigh_deg = units::degrees_from_radians(p.direction(Segment::r_thigh).elevation_rad);
  const double shank_deg = units::degrees_from_radians(p.direction(Segment::r_shank).elevation_rad);
  CHECK(180 - thigh_deg == doctest::Approx(100));
  CHECK(180 - (thigh_deg - shank_deg) == doctest::Approx(112));
}

TEST_CASE("N.A.A. standing legs converge so that the feet meet") {
  const BodyModel model = occsim::test::composite_model("p50");
  const Posture p = naa_posture(1, model);
  const double tilt = p.direction(Segment::r_thigh).elevation_rad;
  CHECK(tilt < 0);  // the right leg leans toward -y, the midline
  CHECK(p.direction(Segment::l_thigh).elevation_rad == doctest::Approx(-tilt));
  // N.A.A. 4 (sitting) keeps MODEL's cumulative settings: feet from position 1, arms from 4.
  const Posture sitting = naa_posture(4, model);
  CHECK(sitting.direction(Segment::r_foot).azimuth_rad == doctest::Approx(units::kPi / 2));
  CHECK(sitting.direction(Segment::r_upper_arm).elevation_rad == 0);
  CHECK(sitting.direction(Segment::r_shank).elevation_rad == 0);
  CHECK_FALSE(named_posture("sitting", model).has_value());
  CHECK(named_posture("naa_7", model)->name == "naa_7");
}
