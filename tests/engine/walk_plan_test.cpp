// Huston's walking by inverse dynamics (engine/walk_plan.h): the stance rule, and the plan's
// floor reaction against the laws it must obey whatever the gait: a body that does not move
// stands on its weight right below its centre of mass, and over a stride of steady walking the
// floor carries the weight on average and neither speeds the body up nor slows it down.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "engine/initial_pose.h"
#include "engine/walk_plan.h"
#include "scenes/assembly.h"
#include "scenes/scene_file.h"
#include "tests/test_support.h"

namespace occsim::engine {
namespace {

constexpr double kG = 9.80665;

// The shipped walking scene's body, gait and floor.
struct Walker {
  scenes::Scene scene =
      scenes::read_scene_file(std::string(OCCSIM_SOURCE_DIR) + "/scenes/walking.toml", {});
  std::unique_ptr<scenes::Assembly> a = scenes::assemble(scene);
  WalkPlanSpec spec() const { return scenes::walk_plan_spec(scene); }
  WalkPlan plan(const PrescribedMotion& motion) const {
    return plan_walk(a->model, a->articulation, motion, a->seated.joint_angles_rad,
                     Eigen::Matrix3d::Identity(), a->pose.p_W_base_m, spec());
  }
  double weight_N() const { return a->model.mass_kg * kG; }
};

TEST_CASE("walk plan: the feet's shares sum to one, one foot at a time in single support") {
  const double stride = 1.1, toe_off = 0.6;
  double worst_sum = 0, largest_step = 0;
  std::array<double, 2> before = stance_shares(0, stride, toe_off);
  CHECK(before[0] == 0.5);  // standing: half each
  const double dt = 1e-4;
  for (double t = dt; t < 3 * stride; t += dt) {
    const std::array<double, 2> s = stance_shares(t, stride, toe_off);
    worst_sum = std::max(worst_sum, std::abs(s[0] + s[1] - 1));
    largest_step = std::max(largest_step, std::abs(s[0] - before[0]));
    before = s;
    const double f = std::fmod(t / stride, 1.0);
    if (f > toe_off - 0.5 + 1e-3 && f < 0.5 - 1e-3) CHECK(s[0] == 1.0);  // right single support
    if (f > toe_off + 1e-3 && f < 1 - 1e-3) CHECK(s[0] == 0.0);          // right swing
  }
  CHECK(worst_sum < 1e-12);
  // Continuous: the hand-over's steepest slope, 15/8 of the share per double support
  // (0.1 stride), over one step, with 1 % for where the step falls.
  CHECK(largest_step <= 1.01 * 15.0 / 8 * dt / (0.1 * stride));
}

TEST_CASE("walk plan: a body that does not move stands on its weight below its centre of mass") {
  const Walker w;
  // The same walker with its joints held, its arms raised forward (which moves its centre of
  // mass ahead of the hips): no gait.
  std::array<Eigen::Vector3d, body::kJointCount> angles = w.a->seated.joint_angles_rad;
  for (body::Joint j : {body::Joint::r_shoulder, body::Joint::l_shoulder})
    angles[body::index_of(j)].x() = M_PI / 2;
  Maneuver still;
  still.hold_other_joints = true;
  const PrescribedMotion motion(still, angles);
  const WalkPlan plan = plan_walk(w.a->model, w.a->articulation, motion, angles,
                                  Eigen::Matrix3d::Identity(), w.a->pose.p_W_base_m, w.spec());
  const Eigen::Vector3d p_base = plan.samples.front().p_base_W_m;
  const BodyState posed = posed_state(
      w.a->articulation,
      initial_pose_from_angles(w.a->articulation, angles, Eigen::Matrix3d::Identity(), p_base));
  double com_x = 0;
  for (std::size_t k = 0; k < posed.links.size(); ++k)
    com_x += w.a->articulation.links[k].mass_kg * posed.links[k].p_WScm_m.x() / w.a->model.mass_kg;
  REQUIRE(com_x - p_base.x() > 0.01);  // the raised arms: 1 cm ahead at least
  for (const WalkSample& s : {plan.samples[10], plan.samples[500]}) {
    const Eigen::Vector3d total = s.force_W_N[0] + s.force_W_N[1];
    // Central differences of a still body are exactly zero but for rounding.
    CHECK(total.z() == doctest::Approx(-w.weight_N()).epsilon(1e-9));
    CHECK(std::abs(total.x()) < 1e-6 * w.weight_N());
    // The shares' weighted centre of pressure is the centre of mass's projection (1 um).
    const double cop_x = s.share[0] * s.cop_W_m[0].x() + s.share[1] * s.cop_W_m[1].x();
    CHECK(std::abs(cop_x - com_x) < 1e-6);
  }
}

TEST_CASE("walk plan: over a stride of steady walking the floor carries the weight on average") {
  const Walker w;
  const WalkPlan plan = w.plan(w.a->motion);
  // The third stride: the gait is periodic after the first (the blend from standing), so the
  // body's momentum is the same at both ends of the stride and the mean resultant of the floor
  // and gravity is zero.
  const double stride = w.scene.motion.gait.stride_s;
  const auto first = static_cast<std::size_t>(std::lround(2 * stride / plan.dt_s));
  const auto end = static_cast<std::size_t>(std::lround(3 * stride / plan.dt_s));
  REQUIRE(end < plan.samples.size());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = first; i < end; ++i)
    mean += (plan.samples[i].force_W_N[0] + plan.samples[i].force_W_N[1]) /
            static_cast<double>(end - first);
  // To the rectangle rule's error over a stride of smooth forces: 0.1 % of the weight.
  CHECK(-mean.z() == doctest::Approx(w.weight_N()).epsilon(1e-3));
  CHECK(std::abs(mean.x()) < 1e-3 * w.weight_N());
  // In single support the stance foot's lowest point is on the floor: the path is made so, then
  // smoothed over 10 ms, which moves it by a fraction of a millimetre where the foot's lowest
  // point jumps (measured: 0.14 mm); 0.5 mm.
  double worst_gap = 0;
  for (std::size_t i = first; i < end; ++i)
    for (std::size_t foot = 0; foot < 2; ++foot)
      if (plan.samples[i].share[foot] == 1.0)
        worst_gap = std::max(worst_gap, std::abs(plan.samples[i].gap_m[foot]));
  CHECK(worst_gap < 5e-4);
}

}  // namespace
}  // namespace occsim::engine
