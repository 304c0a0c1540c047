// Whole-body mass properties: principal axes, invariants and the parallel-axis construction.
#include "body/whole_body.h"

#include <doctest/doctest.h>

#include <Eigen/LU>

#include "body/named_postures.h"
#include "scenes/builtin_subjects.h"
#include "tests/test_support.h"

using namespace occsim;

TEST_CASE("Principal axes are orthonormal, right-handed and diagonalise the inertia tensor") {
  for (const std::string& name : scenes::builtin_subject_names()) {
    const body::BodyModel model = test::composite_model(name);
    for (const std::string& posture : body::posture_names()) {
      const body::MassProperties mp = body::whole_body_mass_properties(
          model, body::hanavan_pose(model, *body::named_posture(posture, model)));
      const Eigen::Matrix3d& v = mp.principal_axes_B;
      CAPTURE(name);
      CAPTURE(posture);
      // 1e-12: Eigen's Jacobi-free tridiagonal solver is orthogonal to rounding.
      CHECK((v.transpose() * v - Eigen::Matrix3d::Identity()).norm() < 1e-12);
      CHECK(v.determinant() == doctest::Approx(1.0).epsilon(1e-12));
      const Eigen::Matrix3d rebuilt = v * mp.principal_moments_kg_m2.asDiagonal() * v.transpose();
      CHECK((rebuilt - mp.I_BCm_B_kg_m2).norm() < 1e-12 * mp.I_BCm_B_kg_m2.norm());
      CHECK(mp.principal_moments_kg_m2(0) <= mp.principal_moments_kg_m2(1));
      CHECK(mp.principal_moments_kg_m2(1) <= mp.principal_moments_kg_m2(2));
      // A rigid body's principal moments obey the triangle inequality.
      CHECK(mp.principal_moments_kg_m2(2) <=
            mp.principal_moments_kg_m2(0) + mp.principal_moments_kg_m2(1));
    }
  }
}

TEST_CASE("Whole-body inertia equals the point-mass sum plus the rotated segment inertias") {
  // Independent of the body frame origin: computed about the top of the head, then moved to the
  // centre of mass with the parallel-axis theorem, it must equal the direct result.
  const body::BodyModel model = test::composite_model("p95");
  const body::BodyPose pose = body::hanavan_pose(model, body::guide_posture(31));
  const body::MassProperties mp = body::whole_body_mass_properties(model, pose);
  Eigen::Matrix3d about_origin = Eigen::Matrix3d::Zero();
  for (const body::SegmentModel& s : model.segments) {
    const body::SegmentPose& sp = pose[body::index_of(s.segment)];
    const Eigen::Vector3d& r = sp.p_BScm_m;
    about_origin += sp.R_BS * s.principal_inertia_kg_m2.asDiagonal() * sp.R_BS.transpose() +
                    s.mass_kg * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  const Eigen::Vector3d& c = mp.p_BCm_m;
  const Eigen::Matrix3d moved =
      about_origin -
      mp.mass_kg * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  CHECK((moved - mp.I_BCm_B_kg_m2).norm() < 1e-12 * mp.I_BCm_B_kg_m2.norm());
}

TEST_CASE("Raising the arms overhead moves the centre of gravity up, not sideways") {
  const body::BodyModel model = test::composite_model("p50");
  const auto com = [&](int position) {
    return body::whole_body_mass_properties(
               model, body::hanavan_pose(model, body::guide_posture(position)))
        .p_BCm_m;
  };
  const Eigen::Vector3d attention = com(1), overhead = com(6);
  // Arms (hands, forearms, upper arms) swing about the shoulder; their mass moment about it turns
  // from pointing down to pointing up, so the body centre rises by 2 * (arm moment) / W.
  double arm_moment = 0;
  const body::BodyPose standing = body::hanavan_pose(model, body::guide_posture(1));
  const double shoulder_z = standing[body::index_of(body::Segment::r_upper_arm)].p_BScm_m.z() +
                            model.joint(body::Joint::r_shoulder).pivot_in_child_m.z();
  for (body::Segment s :
       {body::Segment::r_hand, body::Segment::r_upper_arm, body::Segment::r_forearm,
        body::Segment::l_hand, body::Segment::l_upper_arm, body::Segment::l_forearm})
    arm_moment +=
        model.segment(s).mass_kg * (standing[body::index_of(s)].p_BScm_m.z() - shoulder_z);
  CHECK(attention.z() - overhead.z() ==
        doctest::Approx(2 * arm_moment / model.mass_kg).epsilon(1e-12));
  CHECK(std::abs(overhead.y()) < 1e-12);
  CHECK(overhead.x() == doctest::Approx(attention.x()).epsilon(1e-12));
}
