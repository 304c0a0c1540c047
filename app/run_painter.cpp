#include "app/run_painter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/interrupt.h"
#include "io/output_file.h"
#include "render/mesh_file.h"
#include "render/png_writer.h"

namespace occsim::app {

RunPainter::RunPainter(const scenes::Scene& scene, const std::vector<render::Mesh>& mesh_assets,
                       const body::BodyModel& model, const engine::Articulation& a,
                       const engine::PoseFrame& first, int width, int height,
                       const std::string& camera)
    : scene_(scene),
      articulation_(a),
      camera_(camera),
      renderer_(width, height),
      captioner_(static_cast<float>(height) / 28.0f),
      pulse_(scene.pulse.spec),
      scenery_(run_scenery(scene, mesh_assets, model, a, first)) {
  for (const SceneryPiece& p : scenery_.pieces) meshes_.push_back(renderer_.upload(p.mesh));
  for (std::size_t i = 0; i < scenery_.belts.size(); ++i)
    belt_meshes_.push_back(renderer_.upload(render::Mesh{}));
  for (std::size_t i = 0; i < scenery_.airbags.size(); ++i)
    airbag_meshes_.push_back(renderer_.upload(render::Mesh{}));
  if (scenery_.has_impactor) impactor_mesh_ = renderer_.upload(scenery_.impactor_mesh);
}

render::Camera RunPainter::camera_for(const engine::PoseFrame& pose) const {
  render::Camera c;
  const Eigen::Vector3f target = scenery_.centre_W + Eigen::Vector3f(0.15f, 0, 0);
  c.target_W = target;
  if (camera_ == "side") {
    c.eye_W = target + Eigen::Vector3f(0, 3.4f, -0.35f);
  } else if (camera_ == "front") {
    c.eye_W = target + Eigen::Vector3f(3.6f, 0, -0.45f);
  } else if (camera_ == "top") {
    c.eye_W = target + Eigen::Vector3f(0, 0, -4.2f);
    c.up_W = Eigen::Vector3f(1, 0, 0);
  } else if (camera_ == "iso") {
    c.eye_W = target + Eigen::Vector3f(2.3f, 2.6f, -1.7f);
  } else if (camera_ == "follow") {
    const int head = articulation_.link_of(body::Segment::head);
    c.target_W = pose.p_WScm_m[head].cast<float>();
    c.eye_W = c.target_W + Eigen::Vector3f(0, 2.2f, -0.2f);
  } else if (camera_ == "follow_side" || camera_ == "follow_top") {
    // The segments' mean centre of mass at each frame, from the side or from above, as far as
    // the side and top presets: a travelling swimmer whole, in its sagittal or frontal plane.
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : pose.p_WScm_m) centre += p;
    c.target_W = (centre / static_cast<double>(pose.p_WScm_m.size())).cast<float>();
    const bool top = camera_ == "follow_top";
    c.eye_W = c.target_W + (top ? Eigen::Vector3f(0, 0, -4.2f) : Eigen::Vector3f(0, 3.4f, -0.35f));
    if (top) c.up_W = Eigen::Vector3f(1, 0, 0);
  } else {
    c.eye_W = scene_.render.camera_position_m.cast<float>();
    c.target_W = scene_.render.camera_target_m.cast<float>();
    c.fov_y_deg = static_cast<float>(scene_.render.fov_deg);
  }
  return c;
}

std::string RunPainter::caption(double t_s) const {
  char text[160];
  if (scene_.pulse.spec.shape == engine::PulseShape::none) {
    std::snprintf(text, sizeof text, "%s   t = %.3f s", scene_.name.c_str(), t_s);
  } else {
    // Velocity change so far: the pulse integrated by the midpoint rule at 0.1 ms.
    double dv = 0;
    for (double t = 0.5e-4; t < t_s; t += 1e-4)
      dv -= pulse_.accel_g(t) * engine::kStandardGravity * 1e-4;
    std::snprintf(
        text, sizeof text, "%s   t = %.1f ms   vehicle %.1f g   delta-v %.1f of %.0f km/h",
        scene_.name.c_str(), 1e3 * t_s, pulse_.accel_g(t_s), 3.6 * dv, 3.6 * pulse_.delta_v_mps());
  }
  return text;
}

std::vector<std::uint8_t> RunPainter::paint(const engine::PoseFrame& pose) {
  const render::Camera camera = camera_for(pose);
  // What stays put in W (the interior and mesh files, not riding a segment) is the backdrop of
  // a camera that stays put too; a camera that follows the body draws everything every frame.
  const bool still_camera = camera_.rfind("follow", 0) != 0;
  std::vector<render::Instance> backdrop, items;
  for (std::size_t i = 0; i < scenery_.pieces.size(); ++i) {
    const SceneryPiece& p = scenery_.pieces[i];
    if (std::find(p.hidden_from.begin(), p.hidden_from.end(), camera_) != p.hidden_from.end())
      continue;
    // Interior faces are seen from their outside only, so cameras can look in through a panel
    // from behind it and see a box from every side.
    if (p.kind == SceneryPiece::Kind::interior && p.facing_W.dot(camera.eye_W - p.point_W) <= 0)
      continue;
    (still_camera && p.link < 0 ? backdrop : items)
        .push_back({meshes_[i], placement_W(p, pose), p.colour});
  }
  for (std::size_t b = 0; b < scenery_.belts.size(); ++b) {
    renderer_.replace(belt_meshes_[b], render::ribbon_mesh(webbing_spans(scenery_, b, pose),
                                                           scenery_.webbing_width_m));
    items.push_back({belt_meshes_[b], Eigen::Matrix4f::Identity(), scenery_.belt_colour});
  }
  for (std::size_t b = 0; b < scenery_.airbags.size(); ++b) {
    render::Mesh bag = airbag_mesh(scenery_, b, pose);
    if (bag.positions.empty()) continue;  // not fired yet
    renderer_.replace(airbag_meshes_[b], bag);
    items.push_back({airbag_meshes_[b], Eigen::Matrix4f::Identity(), scenery_.airbag_colour});
  }
  if (const std::optional<Eigen::Matrix4f> m = impactor_placement_W(scenery_, pose))
    items.push_back({impactor_mesh_, *m, scenery_.impactor_colour});
  std::vector<std::uint8_t> rgba = renderer_.draw(backdrop, items, camera);
  const int margin = renderer_.height() / 40;
  captioner_.draw(rgba, renderer_.width(), renderer_.height(), margin, margin,
                  caption(pose.time_s));
  return rgba;
}

std::vector<render::Mesh> load_scene_meshes(const scenes::Scene& scene) {
  std::vector<render::Mesh> meshes;
  std::vector<scenes::Diagnostic> problems;
  for (const scenes::MeshSpec& m : scene.meshes) {
    try {
      meshes.push_back(render::load_mesh_file(m.file_path));
    } catch (const std::runtime_error& e) {
      scenes::Diagnostic d = m.file_given_at;
      d.problem = "\"" + m.file + "\" is not a mesh assimp reads: " + e.what() +
                  " (allowed: OBJ, glTF, GLB, STL, PLY, ...)";
      problems.push_back(std::move(d));
    }
  }
  if (!problems.empty()) throw scenes::InputError(problems);
  return meshes;
}

int render_frames(const scenes::Scene& scene, const std::vector<render::Mesh>& mesh_assets,
                  const body::BodyModel& model, const engine::Articulation& a,
                  const std::vector<engine::PoseFrame>& poses, const std::string& dir, int width,
                  int height, const std::string& camera) {
  if (poses.empty()) return 0;
  io::create_folders(dir);
  RunPainter painter(scene, mesh_assets, model, a, poses.front(), width, height, camera);
  render::PngWriter writer;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    throw_if_interrupted();
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05zu.png", i);
    writer.write((std::filesystem::path(dir) / name).string(), painter.paint(poses[i]), width,
                 height);
  }
  writer.finish();
  return static_cast<int>(poses.size());
}

}  // namespace occsim::app
