// What a run looks like, whoever draws it: the occupant's Hanavan solids, the scene's drawn
// interior faces and mesh files, its belts as webbing, its airbags as their unfolding
// ellipsoids and its impactor as a cylinder behind its face, each with its colour and the frame
// it rides in. RunPainter draws it with OpenGL;
// occsim export writes it as glTF, so that a run opened in a glTF viewer shows what its PNG frames
// show.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "body/body_model.h"
#include "engine/articulation.h"
#include "engine/simulation.h"
#include "render/mesh.h"
#include "restraints/airbag.h"
#include "restraints/belt.h"
#include "scenes/scene.h"

namespace occsim::app {

// One mesh that keeps its shape: a segment's solid, an interior face or a scene mesh file.
struct SceneryPiece {
  enum class Kind { segment, interior, mesh };
  Kind kind = Kind::segment;
  std::string name;                      // segment name, surface name, or mesh file stem
  render::Mesh mesh;                     // in the piece's frame
  Eigen::Vector3f colour;                // linear RGB 0..1
  int link = -1;                         // link whose frame the piece rides in; -1: W
  Eigen::Matrix4f placement;             // piece frame to the link's centre-of-mass frame (or W)
  Eigen::Vector3f facing_W{0, 0, 0};     // interior faces: the outward normal, seen from it only
  Eigen::Vector3f point_W{0, 0, 0};      // interior faces: a point of the face
  std::vector<std::string> hidden_from;  // camera presets that do not draw it
};

struct RunScenery {
  std::vector<SceneryPiece> pieces;  // segments (link order), interior faces, mesh files
  std::vector<restraints::BeltSpec> belts;
  Eigen::Vector3f centre_W;  // mean of the segments' centres of mass at t = 0, m
  float webbing_width_m = 0;
  Eigen::Vector3f belt_colour;
  std::vector<restraints::AirbagSpec> airbags;
  std::vector<body::Solid> link_solids;  // per link, for the dents the body makes in a bag
  Eigen::Vector3f airbag_colour;
  // The scene's impactor ([impactor]), if it has one: a cylinder along its own z, centred, as
  // long as the arm the run draws behind the face (restraints/impactor.h).
  bool has_impactor = false;
  render::Mesh impactor_mesh;
  Eigen::Vector3f impactor_colour;
  std::size_t drawn_points = 0;  // a pose's: the belts' in scene order, then the impactor's
};

// Returns the scenery of a scene's run; `mesh_assets` are the scene's mesh files as
// load_scene_meshes reads them, `first` the pose at t = 0.
RunScenery run_scenery(const scenes::Scene& scene, const std::vector<render::Mesh>& mesh_assets,
                       const body::BodyModel& model, const engine::Articulation& a,
                       const engine::PoseFrame& first);

// Returns the webbing of belt b at a pose as straight spans in W, each turned to lie flat on the
// body (facing the occupant's centre at t = 0), through the points the run put there (the pose's
// drawn points, the belts' in scene order) or, for a pose without them, the scene's routing.
std::vector<render::RibbonSpan> webbing_spans(const RunScenery& scenery, std::size_t b,
                                              const engine::PoseFrame& pose);

// Returns the impactor's cylinder frame to W at a pose (centred between the face and the arm
// point the run drew, z along the impactor's axis), or nothing for a scene without one or a
// pose without the points.
std::optional<Eigen::Matrix4f> impactor_placement_W(const RunScenery& scenery,
                                                    const engine::PoseFrame& pose);

// Returns airbag b's ellipsoid at a pose's time (W; zero semi-axes before it fires).
restraints::AirbagEllipsoid airbag_at(const RunScenery& scenery, std::size_t b,
                                      const engine::PoseFrame& pose);

// Returns airbag b's surface at a pose (W), dented where the body's solids press into it: each
// vertex inside a solid moves along the bag's inward normal to where it leaves the solid. Empty
// before the bag fires.
render::Mesh airbag_mesh(const RunScenery& scenery, std::size_t b, const engine::PoseFrame& pose);

// Returns a pose's placement of a piece: piece frame to W.
Eigen::Matrix4f placement_W(const SceneryPiece& piece, const engine::PoseFrame& pose);

}  // namespace occsim::app
