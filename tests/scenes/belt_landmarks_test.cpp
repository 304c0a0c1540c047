// The named landmarks on the torso's solids (scenes/belt_landmarks.h): one table names them for
// the belts and the impactor, and each lies on its segment's surface.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "scenes/belt_landmarks.h"
#include "tests/test_support.h"

namespace occsim::scenes {
namespace {

TEST_CASE("every named landmark lies on its torso solid's side, the thorax's front ones in front") {
  const body::BodyModel model = test::composite_model("p50");
  const std::vector<std::string>& all = belt_landmark_names();
  CHECK(all.size() == 8);
  for (const std::string& name : all) {
    CAPTURE(name);
    const std::optional<BeltLandmark> l = belt_landmark(model, name);
    REQUIRE(l.has_value());
    const auto& c = std::get<body::EllipticalCylinder>(model.segment(l->segment).solid);
    const Eigen::Vector3d& p = l->point_m;
    // On the elliptical side (x/a)^2 + (y/b)^2 = 1 within its length, or on its top end (the
    // shoulders): 1e-12 is round-off on the square root that placed it.
    const double side = std::pow(p.x() / c.semi_axis_x_m, 2) + std::pow(p.y() / c.semi_axis_y_m, 2);
    const bool on_top = std::abs(p.z() + 0.5 * c.length_m) < 1e-12 && side <= 1;
    CHECK((std::abs(side - 1) < 1e-12 || on_top));
    CHECK(std::abs(p.z()) <= 0.5 * c.length_m + 1e-12);
  }
  // The impactor's targets are the landmarks on the front of the upper torso, and only those.
  for (std::string_view name : thorax_front_landmark_names()) {
    CAPTURE(name);
    REQUIRE(std::find(all.begin(), all.end(), std::string(name)) != all.end());
    const BeltLandmark l = *belt_landmark(model, std::string(name));
    CHECK(l.segment == body::Segment::upper_torso);
    CHECK(l.point_m.x() > 0);  // the segment frame's x points forward (the front)
  }
  CHECK(thorax_front_landmark_names().size() == 4);
  CHECK(!belt_landmark(model, "left_ear").has_value());
}

}  // namespace
}  // namespace occsim::scenes
