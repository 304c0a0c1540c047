#include "app/gltf_run.h"

#include <Eigen/Geometry>
#include <cmath>

namespace occsim::app {
namespace {

// Returns the index of the material of this colour and sidedness, adding it if it is new.
unsigned material_for(std::vector<render::GltfMaterial>& materials, const std::string& name,
                      const Eigen::Vector3f& colour, bool double_sided) {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].colour == colour && materials[i].double_sided == double_sided)
      return static_cast<unsigned>(i);
  materials.push_back({name, colour, double_sided});
  return static_cast<unsigned>(materials.size() - 1);
}

std::string material_name(const SceneryPiece& p) {
  switch (p.kind) {
    case SceneryPiece::Kind::segment:
      return "body";
    case SceneryPiece::Kind::interior:
      return p.name.rfind("seat", 0) == 0 ? "seat" : "interior";
    case SceneryPiece::Kind::mesh:
      return p.name;
  }
  return p.name;
}

// Appends the key of a placement (rotation and uniform or axis scale, no shear) to a part.
void add_key(render::GltfPart& part, const Eigen::Matrix4f& m) {
  Eigen::Matrix3f r = m.block<3, 3>(0, 0);
  const Eigen::Vector3f scale(r.col(0).norm(), r.col(1).norm(), r.col(2).norm());
  for (int c = 0; c < 3; ++c) r.col(c) /= scale[c];
  part.position_m.push_back(m.block<3, 1>(0, 3));
  part.rotation.push_back(Eigen::Quaternionf(r).normalized());
  part.scale.push_back(scale);
}

// Drops the scale keys of a part whose scale is 1 throughout (a segment, a mesh at scale 1).
void drop_unit_scale(render::GltfPart& part) {
  for (const Eigen::Vector3f& s : part.scale)
    if ((s - Eigen::Vector3f::Ones()).cwiseAbs().maxCoeff() > 1e-6f) return;
  part.scale.clear();
}

}  // namespace

GltfRun gltf_run(const RunScenery& scenery, const std::vector<engine::PoseFrame>& poses) {
  GltfRun g;
  for (const engine::PoseFrame& f : poses) g.times_s.push_back(f.time_s);
  for (const SceneryPiece& p : scenery.pieces) {
    // Closed solids and interior faces are seen from outside only (the frames cull an interior
    // face seen from behind); a mesh file may be open, and the frames draw both its sides.
    const bool double_sided = p.kind == SceneryPiece::Kind::mesh;
    render::GltfPart part{
        p.name,      p.mesh, material_for(g.materials, material_name(p), p.colour, double_sided),
        p.placement, {},     {},
        {}};
    if (p.link >= 0) {
      for (const engine::PoseFrame& f : poses) add_key(part, placement_W(p, f));
      drop_unit_scale(part);
    }
    g.parts.push_back(std::move(part));
  }
  const unsigned webbing = material_for(g.materials, "webbing", scenery.belt_colour, true);
  const render::Mesh unit = render::unit_ribbon_mesh(scenery.webbing_width_m);
  for (std::size_t b = 0; b < scenery.belts.size(); ++b) {
    const restraints::BeltSpec& belt = scenery.belts[b];
    const std::size_t first = g.parts.size();
    for (const std::string& span : belt.span_names)
      g.parts.push_back(
          {"webbing_" + span, unit, webbing, Eigen::Matrix4f::Identity(), {}, {}, {}});
    for (const engine::PoseFrame& f : poses) {
      const std::vector<render::RibbonSpan> spans = webbing_spans(scenery, b, f);
      for (std::size_t s = 0; s < spans.size(); ++s) {
        render::GltfPart& part = g.parts[first + s];
        part.position_m.push_back(spans[s].start);
        part.rotation.push_back(Eigen::Quaternionf(spans[s].R_WS).normalized());
        // glTF forbids a zero scale in no rule, but a span of no length has no direction: keep
        // a micrometre.
        part.scale.emplace_back(std::max(spans[s].length_m, 1e-6f), 1.0f, 1.0f);
      }
    }
  }
  const unsigned fabric = material_for(g.materials, "airbag", scenery.airbag_colour, false);
  const render::Mesh sphere = render::solid_mesh(body::Sphere{1.0}, 48);
  for (std::size_t b = 0; b < scenery.airbags.size(); ++b) {
    render::GltfPart part{"airbag_" + scenery.airbags[b].name,
                          sphere,
                          fabric,
                          Eigen::Matrix4f::Identity(),
                          {},
                          {},
                          {}};
    for (const engine::PoseFrame& f : poses) {
      const restraints::AirbagEllipsoid e = airbag_at(scenery, b, f);
      part.position_m.push_back(e.centre_W_m.cast<float>());
      part.rotation.push_back(Eigen::Quaternionf(e.R_WB.cast<float>()).normalized());
      // A unit sphere scaled to the semi-axes (a micrometre before firing: see the webbing).
      part.scale.push_back(e.semi_axes_m.cast<float>().cwiseMax(1e-6f));
    }
    g.parts.push_back(std::move(part));
  }
  if (scenery.has_impactor) {
    render::GltfPart part{"impactor",
                          scenery.impactor_mesh,
                          material_for(g.materials, "impactor", scenery.impactor_colour, false),
                          Eigen::Matrix4f::Identity(),
                          {},
                          {},
                          {}};
    for (const engine::PoseFrame& f : poses) {
      const std::optional<Eigen::Matrix4f> m = impactor_placement_W(scenery, f);
      if (!m) break;  // poses without drawn points (none are written so)
      part.position_m.push_back(m->block<3, 1>(0, 3));
      part.rotation.push_back(Eigen::Quaternionf(Eigen::Matrix3f(m->block<3, 3>(0, 0))));
    }
    if (part.position_m.size() == poses.size()) g.parts.push_back(std::move(part));
  }
  return g;
}

}  // namespace occsim::app
