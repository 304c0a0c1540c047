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

// Returns a flat ribbon of width_m along a polyline (a belt's webbing), facing `side` where it
// can (the ribbon's face turns about each span's direction toward it).
Mesh ribbon_mesh(const std::vector<Eigen::Vector3f>& points, float width_m,
                 const Eigen::Vector3f& side);

}  // namespace occsim::render
