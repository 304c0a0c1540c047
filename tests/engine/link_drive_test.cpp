// The link drive (engine/link_drive.h) against its law: a free upper torso in a Bullet world,
// driven along a smooth prescribed motion, follows it to the drive's own error bound, and does
// nothing before t = 0.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "engine/link_drive.h"
#include "engine/uniform_field.h"
#include "engine/world.h"
#include "tests/test_support.h"

namespace occsim::engine {
namespace {

constexpr double kDt = 1e-4;

// A 5 Hz cosine bump, 50 mm forward and 30 mm down with 20 degrees of pitch, tabulated every
// 0.5 ms like a filmed record: peak acceleration 0.05 (2 pi 5)^2 = 49 m/s^2.
PrescribedPath bump() {
  PrescribedPath p;
  for (int i = 0; i <= 400; ++i) {
    const double t = 5e-4 * i, s = 1 - std::cos(2 * M_PI * 5 * t);
    p.time_s.push_back(t);
    p.dx_m.push_back(0.05 * s);
    p.dy_m.push_back(0);
    p.dz_m.push_back(0.03 * s);
    p.pitch_rad.push_back(-20 * M_PI / 180 / 2 * s);
  }
  return p;
}

TEST_CASE("a driven link follows its prescribed motion to the drive's error bound") {
  const body::BodyModel model = test::composite_model("p50");
  const Articulation a = single_segment_articulation(model, body::Segment::upper_torso);
  InitialPose pose;
  pose.R_PC.resize(a.links.size());
  World world(model, a, pose, kDt, false);
  LinkDriveSpec spec;
  spec.link = 0;
  spec.point_S_m = {0, 0, -0.2};  // 0.2 m above the centre of mass (segment z down here)
  spec.path = bump();
  LinkDrive drive(a, spec);
  UniformField gravity(a, {0, 0, 9.80665}, nullptr);  // a steady load the drive must carry
  Loads loads = Loads::zero(1);
  // Before t = 0 the drive does nothing.
  world.set_time(-kDt);
  drive.add_loads(world.state(), loads);
  CHECK(loads.force_W_N[0].norm() == 0);
  CHECK(loads.torque_W_Nm[0].norm() == 0);
  world.set_time(0);
  const Eigen::Vector3d p0 = world.state().links[0].p_WScm_m + spec.point_S_m;
  double worst_m = 0, worst_rad = 0;
  for (int n = 0; n < 2000; ++n) {
    const BodyState s = world.state();
    loads.clear();
    gravity.add_loads(s, loads);
    drive.add_loads(s, loads);
    world.step(loads);
    const BodyState& e = world.state();
    const double t = e.time_s, bump_s = 1 - std::cos(2 * M_PI * 5 * t);
    const Eigen::Vector3d target = p0 + Eigen::Vector3d(0.05, 0, 0.03) * bump_s;
    const Eigen::Matrix3d R_target =
        Eigen::AngleAxisd(-20 * M_PI / 180 / 2 * bump_s, Eigen::Vector3d::UnitY())
            .toRotationMatrix();
    worst_m =
        std::max(worst_m, (e.links[0].p_WScm_m + e.links[0].R_WS * spec.point_S_m - target).norm());
    worst_rad =
        std::max(worst_rad, Eigen::AngleAxisd(R_target * e.links[0].R_WS.transpose()).angle());
  }
  MESSAGE("worst error " << 1e3 * worst_m << " mm, " << worst_rad * 180 / M_PI << " deg");
  // The bound: the 5 ms moving average takes 1 - sinc(pi 5 Hz 5 ms) = 0.1 % of the bump (50 um
  // of 58 mm), the spring lags by about peak acceleration over w^2 (49 / 1885^2 = 14 um) plus
  // gravity's 3 um; 0.1 mm and 0.05 degrees hold them with room.
  CHECK(worst_m < 1e-4);
  CHECK(worst_rad < 0.05 * M_PI / 180);
}

}  // namespace
}  // namespace occsim::engine
