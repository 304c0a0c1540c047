// The probes' farthest points (engine/solid_support.h): solved at the end sections and carried
// linearly between them, against each section solved on its own and against its rim.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "engine/solid_support.h"
#include "tests/test_support.h"

namespace occsim::engine {
namespace {

// Directions all round the sphere (a spiral), the axes and their opposites among them.
std::vector<Eigen::Vector3d> directions() {
  std::vector<Eigen::Vector3d> out{Eigen::Vector3d::UnitX(),  Eigen::Vector3d::UnitY(),
                                   Eigen::Vector3d::UnitZ(),  -Eigen::Vector3d::UnitX(),
                                   -Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ()};
  constexpr int kSpiral = 200;
  for (int i = 0; i < kSpiral; ++i) {
    const double z = 1 - (2 * i + 1.0) / kSpiral;
    const double phi = 2.399963229728653 * i;  // the golden angle
    const double r = std::sqrt(1 - z * z);
    out.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  return out;
}

TEST_CASE("every probe's farthest point equals its section's own, for both body models") {
  for (const body::BodyModel& model : {test::composite_model("p50"), test::huston_model("m50")}) {
    for (const body::SegmentModel& seg : model.segments) {
      const std::vector<ContactProbe> probes = contact_probes(seg.solid);
      std::vector<Eigen::Vector3d> carried(probes.size());
      for (const Eigen::Vector3d& d : directions()) {
        probe_supports_m(seg.solid, probes, d, carried.data());
        for (std::size_t i = 0; i < probes.size(); ++i) {
          const Eigen::Vector3d own = probe_support_m(seg.solid, probes[i], d);
          CAPTURE(body::name_of(seg.segment));
          CAPTURE(i);
          // Carrying the end sections' points along is exact but for rounding: 1e-12 m is a
          // thousand times the rounding of a 0.5 m segment's coordinates.
          CHECK((carried[i] - own).norm() < 1e-12);
          // And it is the section's farthest point: none of its rim points lies farther along d
          // (the rim samples the same ellipse; rounding allowance as above).
          for (const Eigen::Vector3d& r : probes[i].rim_m) CHECK(r.dot(d) <= own.dot(d) + 1e-12);
        }
      }
    }
  }
}

}  // namespace
}  // namespace occsim::engine
