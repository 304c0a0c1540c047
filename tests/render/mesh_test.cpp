// Meshes of the solids and the webbing: triangles wound counter-clockwise seen from outside, as
// glTF viewers cull them, none without area, vertex normals on the side the triangles face; a
// webbing ribbon is its spans' unit ribbons placed and stretched.
#include <doctest/doctest.h>

#include <Eigen/Geometry>

#include "render/mesh.h"
#include "tests/test_support.h"

namespace occsim {
namespace {

TEST_CASE("every triangle of a segment's solid faces away from its centre of mass") {
  for (const body::BodyModel& model : {test::composite_model("p50"), test::huston_model("m50")})
    for (const body::SegmentModel& segment : model.segments) {
      const body::Segment s = segment.segment;
      CAPTURE(body::name_of(s));
      const render::Mesh m = render::solid_mesh(model.segment(s).solid);
      REQUIRE(m.indices.size() % 3 == 0);
      for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const Eigen::Vector3f& a = m.positions[m.indices[t]];
        const Eigen::Vector3f& b = m.positions[m.indices[t + 1]];
        const Eigen::Vector3f& c = m.positions[m.indices[t + 2]];
        const Eigen::Vector3f face = (b - a).cross(c - a);
        // Convex solids around their centroid (the mesh origin): the counter-clockwise normal
        // points away from it, and the triangle has area.
        REQUIRE(face.norm() > 1e-9f);
        REQUIRE(face.dot((a + b + c) / 3) > 0);
        for (std::size_t k = 0; k < 3; ++k) REQUIRE(m.normals[m.indices[t + k]].dot(face) > 0);
      }
    }
}

TEST_CASE("a ribbon is its spans' unit ribbons, stretched along each span") {
  const std::vector<Eigen::Vector3f> points = {{0, 0, 0}, {0.3f, 0.1f, -0.2f}, {0.5f, 0.4f, 0}};
  const Eigen::Vector3f side(0, 0, 1);
  std::vector<render::RibbonSpan> spans;
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    spans.push_back(render::ribbon_span(points[i], points[i + 1], side));
  const render::Mesh ribbon = render::ribbon_mesh(spans, 0.05f);
  REQUIRE(ribbon.positions.size() == 8);
  for (std::size_t i = 0; i < spans.size(); ++i) {
    const render::RibbonSpan& s = spans[i];
    // A proper rotation, its x along the span, its length the points' distance.
    CHECK(s.R_WS.determinant() == doctest::Approx(1).epsilon(1e-6));
    CHECK(s.length_m == doctest::Approx((points[i + 1] - points[i]).norm()));
    CHECK((s.start + s.length_m * s.R_WS.col(0) - points[i + 1]).norm() < 1e-6f);
    // The width lies across the span and across `side`; the face turns toward `side`.
    CHECK(std::abs(s.R_WS.col(1).dot(side)) < 1e-6f);
    CHECK((-s.R_WS.col(2)).dot(side) > 0);
    // Its two long edges are the span's ends +-half the width across.
    const Eigen::Vector3f half = 0.025f * s.R_WS.col(1);
    CHECK((ribbon.positions[4 * i] - (points[i] - half)).norm() < 1e-6f);
    CHECK((ribbon.positions[4 * i + 2] - (points[i + 1] + half)).norm() < 1e-6f);
  }
}

}  // namespace
}  // namespace occsim
