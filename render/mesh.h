// Triangle meshes of Hanavan's solids (in the solid frame) and of flat shapes, with smooth
// normals on curved surfaces and flat ones on end faces.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "body/solids.h"

namespace occsim::render {

struct Mesh {
  std::vector<Eigen::Vector3f> positions;  // m, in the mesh's frame
  std::vector<Eigen::Vector3f> normals;    // unit, per vertex
  std::vector<std::uint32_t> indices;      // triangles, counter-clockwise seen from outside
};

// Returns a mesh of the solid with `segments` vertices around each ring: a few thousand
// triangles for the whole body at 24, since llvmpipe's cost is in vertices.
Mesh solid_mesh(const body::Solid& solid, int segments = 24);

// Returns a rectangle centred on `centre` with edge vectors 2 half_u and 2 half_v, facing n.
Mesh rectangle_mesh(const Eigen::Vector3f& centre, const Eigen::Vector3f& half_u,
                    const Eigen::Vector3f& half_v, const Eigen::Vector3f& n);

// A straight span of webbing from `start` along R_WS's x column for length_m, its width along
// the y column and its face (the side it shows) along minus the z column.
struct RibbonSpan {
  Eigen::Vector3f start;
  Eigen::Matrix3f R_WS;  // span frame S to W
  float length_m = 0;
};

// Returns the span from p0 to p1 turned about its direction to face `side` where it can.
RibbonSpan ribbon_span(const Eigen::Vector3f& p0, const Eigen::Vector3f& p1,
                       const Eigen::Vector3f& side);

// Returns the mesh of a span of length 1 and width width_m in its frame S (x from 0 to 1, y from
// -width/2 to width/2, facing -z): scaled by length_m along x and placed by the span, it is the
// span's part of ribbon_mesh.
Mesh unit_ribbon_mesh(float width_m);

// Returns a flat ribbon of width_m over the spans (a belt's webbing), in W.
Mesh ribbon_mesh(const std::vector<RibbonSpan>& spans, float width_m);

}  // namespace occsim::render
