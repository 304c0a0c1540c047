// Draws the frames of a run: its scenery (app/run_scenery.h) from a camera preset, with a time
// and pulse caption.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/run_scenery.h"
#include "body/body_model.h"
#include "engine/articulation.h"
#include "engine/contact.h"
#include "engine/pulse.h"
#include "engine/simulation.h"
#include "render/caption.h"
#include "render/renderer.h"
#include "scenes/scene.h"

namespace occsim::app {

class RunPainter {
 public:
  // Prepares the meshes of a scene's occupant and interior for width x height frames seen by
  // `camera` (side, front, top, iso, follow, custom); `mesh_assets` are the scene's mesh files
  // as load_scene_meshes reads them; `first` is the pose at t = 0, which frames the presets.
  RunPainter(const scenes::Scene& scene, const std::vector<render::Mesh>& mesh_assets,
             const body::BodyModel& model, const engine::Articulation& a,
             const engine::PoseFrame& first, int width, int height, const std::string& camera);
  // Returns the frame of a pose, RGBA8, top row first.
  std::vector<std::uint8_t> paint(const engine::PoseFrame& pose);
  // Returns the camera for a pose (it moves only for "follow").
  render::Camera camera_for(const engine::PoseFrame& pose) const;
  // Returns the renderer (for projections in tests).
  const render::Renderer& renderer() const { return renderer_; }

 private:
  std::string caption(double t_s) const;

  const scenes::Scene& scene_;
  const engine::Articulation& articulation_;
  std::string camera_;
  render::Renderer renderer_;
  render::Captioner captioner_;
  engine::Pulse pulse_;
  RunScenery scenery_;
  std::vector<int> meshes_;         // per scenery piece
  std::vector<int> belt_meshes_;    // per belt
  std::vector<int> airbag_meshes_;  // per airbag
  int impactor_mesh_ = -1;          // the impactor's cylinder, if the scene has one
};

// Returns the scene's mesh files read through assimp, in scene order (scene.meshes); throws
// scenes::InputError naming the file, line and key of each one assimp cannot read.
std::vector<render::Mesh> load_scene_meshes(const scenes::Scene& scene);

// Renders one PNG per pose into `dir` (frame_00000.png, ...), encoding on a thread per core;
// returns the number of frames. `mesh_assets` as for RunPainter.
int render_frames(const scenes::Scene& scene, const std::vector<render::Mesh>& mesh_assets,
                  const body::BodyModel& model, const engine::Articulation& a,
                  const std::vector<engine::PoseFrame>& poses, const std::string& dir, int width,
                  int height, const std::string& camera);

}  // namespace occsim::app
