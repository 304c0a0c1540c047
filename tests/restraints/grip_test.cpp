// The driver's grip on the rim against its law: a spring to the rim point that holds a hand's
// weight at mg/k, never lets go while settling, and lets go for good once its force passes the
// release force in the crash.
#include <doctest/doctest.h>

#include "restraints/grip.h"

namespace occsim::restraints {
namespace {

engine::BodyState hand_at(double t_s, const Eigen::Vector3d& p_W_m) {
  engine::BodyState s;
  s.time_s = t_s;
  s.links.push_back(
      {Eigen::Matrix3d::Identity(), p_W_m, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  s.joints.resize(1);
  return s;
}

TEST_CASE("a grip pulls the hand back to the rim and lets go once, in the crash only") {
  GripSpec spec;
  spec.name = "r_hand";
  spec.link = 0;
  spec.rim_W_m = {0.4, 0.2, -0.5};
  Grips grips({spec});
  engine::Loads loads = engine::Loads::zero(1);
  // 4 mm below the rim: k x = 5000 N/m x 4 mm = 20 N upward (-z), about an arm's share.
  grips.add_loads(hand_at(0.0, spec.rim_W_m + Eigen::Vector3d(0, 0, 0.004)), loads);
  CHECK(loads.force_W_N[0].z() == doctest::Approx(-20));
  // Settling (t < 0) never lets go, however hard it pulls.
  loads.clear();
  grips.add_loads(hand_at(-0.5, spec.rim_W_m + Eigen::Vector3d(0.2, 0, 0)), loads);
  CHECK(!grips.released(0));
  CHECK(loads.force_W_N[0].x() == doctest::Approx(-1000));
  // In the crash, past 400 N it lets go and stays open when the hand comes back.
  loads.clear();
  grips.add_loads(hand_at(0.03, spec.rim_W_m + Eigen::Vector3d(0.1, 0, 0)), loads);
  CHECK(grips.released(0));
  CHECK(loads.force_W_N[0].norm() == 0);
  grips.add_loads(hand_at(0.04, spec.rim_W_m), loads);
  CHECK(loads.force_W_N[0].norm() == 0);
  // The state says so, and restores.
  Grips again({spec});
  CHECK(again.restore_state_words(grips.state_words()));
  CHECK(again.released(0));
  CHECK(!again.restore_state_words({0.5}));
}

}  // namespace
}  // namespace occsim::restraints
