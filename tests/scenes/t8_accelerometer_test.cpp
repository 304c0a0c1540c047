// The mid-spine (T8) accelerometer (body/thoracic_spine.h, engine/recorder.h): a point fixed in
// the upper torso reads the second derivative of its own path, in inertial space and the upper
// torso's axes, as the centre of mass's accelerometer reads the centre of mass's.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "body/thoracic_spine.h"
#include "tests/scene_runner.h"

namespace occsim {
namespace {

constexpr double kG = 9.80665;

// Returns the largest difference (g) between an accelerometer's three channels and the backward
// second difference of the path of its point p_S (m, upper torso frame), plus the vehicle
// frame's acceleration along x, in the upper torso's axes; and the accelerometer's peak (g).
std::pair<double, double> largest_error_g(const Channels& c, const std::string& accelerometer,
                                          const Eigen::Vector3d& p_S) {
  const auto col = [&](const std::string& n) {
    const std::vector<double> v = c.column_values(n);
    REQUIRE_MESSAGE(!v.empty(), n);
    return v;
  };
  const std::vector<double> t = col("time_s"), frame = col("vehicle_ax_unfiltered_g");
  std::vector<double> p[3], q[4], a[3];
  for (int i = 0; i < 3; ++i) {
    p[i] = col(std::string("upper_torso_") + "xyz"[i] + "_m");
    a[i] = col(accelerometer + "_a" + "xyz"[i] + "_unfiltered_g");
  }
  for (int i = 0; i < 4; ++i) q[i] = col(std::string("upper_torso_q") + "wxyz"[i]);
  const auto R_WS = [&](std::size_t j) -> Eigen::Matrix3d {
    return Eigen::Quaterniond(q[0][j], q[1][j], q[2][j], q[3][j]).toRotationMatrix();
  };
  const auto point = [&](std::size_t j) -> Eigen::Vector3d {
    Eigen::Vector3d p_W(p[0][j], p[1][j], p[2][j]);
    p_W += R_WS(j) * p_S;
    return p_W;
  };
  double error = 0, peak = 0;
  const double dt = t[1] - t[0];
  for (std::size_t j = 2; j < t.size(); ++j) {
    const Eigen::Vector3d a_W = (point(j) - 2 * point(j - 1) + point(j - 2)) / (dt * dt) +
                                Eigen::Vector3d(frame[j] * kG, 0, 0);
    const Eigen::Vector3d read_g(a[0][j], a[1][j], a[2][j]);
    error = std::max(error, (R_WS(j).transpose() * a_W / kG - read_g).norm());
    peak = std::max(peak, read_g.norm());
  }
  return {error, peak};
}

TEST_CASE("the T8 accelerometer reads the second derivative of T8's path, as the chest's does") {
  // Forman's standard belt, the case the channel is compared in: the upper torso pitches
  // forward at up to 20 rad/s while it decelerates at 40-60 g. Both models: their T8 lies at
  // different heights of their upper torsos.
  // Per model: the check's resolution, the centre of mass's own (measured, with room).
  const std::pair<const char*, double> models[] = {{"hanavan15", 0.05}, {"huston17", 0.1}};
  for (const std::pair<const char*, double>& m : models) {
    // Named copies, not structured bindings: clang cannot capture those in CAPTURE's lambda.
    const char* const model = m.first;
    const double resolution_g = m.second;
    CAPTURE(std::string(model));
    const scenes::Scene scene = scenes::read_scene_file(
        std::string(OCCSIM_SOURCE_DIR) + "/scenes/validation/forman2009_standard_belt.toml",
        {std::string("occupant.model=") + model});
    const std::unique_ptr<scenes::Assembly> a = scenes::assemble(scene);
    const engine::RunResult run = engine::simulate(*a->world, a->elements, a->settings);
    const Eigen::Vector3d t8 = body::t8_in_upper_torso_m(a->model);
    const auto [chest_error, chest_peak] =
        largest_error_g(run.channels, "chest", Eigen::Vector3d::Zero());
    const auto [t8_error, t8_peak] = largest_error_g(run.channels, "t8", t8);
    MESSAGE(std::string(model) << ": centre of mass " << chest_error << " g off at most, peak "
                               << chest_peak << " g; T8 " << t8_error << " g off, peak " << t8_peak
                               << " g");
    // The integrator's positions follow p' = p + (v + a dt) dt, so the backward second
    // difference of the centre of mass's path is close to the step's acceleration: 0.03 g apart
    // at most with hanavan15 and 0.075 g with huston17, the resolution of the check (the same for
    // both points). A point off the centre of mass adds the rotation's integration and w taken
    // at the step's end, terms of alpha w r dt (below 0.06 g with alpha up to 3000 rad/s^2 and w
    // up to 20 rad/s, not at once): T8 may be off by the resolution plus 0.02 g, 0.05 % of the
    // peaks. The T8 point misplaced by 1 cm would be off by alpha r, up to 3 g.
    CHECK(chest_error < resolution_g);
    CHECK(t8_error < chest_error + 0.02);
    // Which of the two peaks is higher is not a property of the accelerometers: it follows the
    // upper torso's pitching as the belt loads it and the seat back takes its rebound
    // (hanavan15's T8 read 58.5 g against the centre of mass's 47.9 once, 56.2 against 56.2 g
    // since the contacts' elastic force is their probes' mean; huston17's 40.5 against 43.4),
    // so no order is asserted.
  }
}

}  // namespace
}  // namespace occsim
