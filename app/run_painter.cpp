#include "app/run_painter.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/interrupt.h"
#include "io/output_file.h"
#include "render/mesh_file.h"
#include "render/png_writer.h"
#include "scenes/assembly.h"
#include "scenes/vehicle_file.h"

namespace occsim::app {
namespace {

// Colours (linear RGB): skin for the body, blue-grey for the seat, light grey for the rest of
// the interior, orange for the webbing.
const Eigen::Vector3f kBody(0.78f, 0.55f, 0.42f);
const Eigen::Vector3f kSeat(0.22f, 0.30f, 0.48f);
const Eigen::Vector3f kInterior(0.62f, 0.63f, 0.66f);
const Eigen::Vector3f kBelt(0.95f, 0.45f, 0.05f);
// An unbounded plane is drawn as a square of this half size around its point.
constexpr float kUnboundedHalfSizeM = 1.2f;
constexpr float kWebbingWidthM = 0.048f;

Eigen::Matrix4f pose_matrix(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) = q.toRotationMatrix().cast<float>();
  m.block<3, 1>(0, 3) = p.cast<float>();
  return m;
}

Eigen::Vector3d point_W(const engine::BeltPoint& p, const engine::PoseFrame& pose) {
  if (p.link < 0) return p.p_m;
  return pose.p_WScm_m[p.link] + pose.q_WS[p.link] * p.p_m;
}

}  // namespace

RunPainter::RunPainter(const scenes::Scene& scene, const std::vector<render::Mesh>& mesh_assets,
                       const body::BodyModel& model, const engine::Articulation& a,
                       const engine::PoseFrame& first, int width, int height,
                       const std::string& camera)
    : scene_(scene),
      articulation_(a),
      camera_(camera),
      renderer_(width, height),
      captioner_(static_cast<float>(height) / 28.0f),
      pulse_(scene.pulse.spec) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : first.p_WScm_m) centre += p;
  centre_W_ = (centre / static_cast<double>(first.p_WScm_m.size())).cast<float>();
  for (const engine::Link& l : a.links)
    segment_meshes_.push_back(renderer_.upload(render::solid_mesh(model.segment(l.segment).solid)));
  for (const scenes::SurfaceSpec& spec : scene.surfaces) {
    if (!spec.drawn) continue;
    const bool seat = spec.name.rfind("seat", 0) == 0;
    for (const engine::ContactFace& f :
         scenes::contact_surface(scenes::surface_on_track(scene, spec)).faces) {
      const Eigen::Vector3f n = f.normal_W.cast<float>();
      const Eigen::Vector3f u = f.u_W.cast<float>();
      const Eigen::Vector3f v = n.cross(u);
      const bool bounded = f.half_size_m.x() > 0;
      const float hu = bounded ? static_cast<float>(f.half_size_m.x()) : kUnboundedHalfSizeM;
      const float hv = bounded ? static_cast<float>(f.half_size_m.y()) : kUnboundedHalfSizeM;
      interior_.push_back(
          {f,
           {renderer_.upload(render::rectangle_mesh(f.point_W_m.cast<float>(), hu * u, hv * v, n)),
            Eigen::Matrix4f::Identity(), seat ? kSeat : kInterior}});
    }
  }
  for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
    const scenes::MeshSpec& m = scene.meshes[i];
    Eigen::Matrix4f placement = Eigen::Matrix4f::Identity();
    placement.block<3, 3>(0, 0) =
        (scenes::orientation_from_roll_pitch_yaw(m.rotation_rad) * m.scale).cast<float>();
    placement.block<3, 1>(0, 3) = m.position_m.cast<float>();
    const int link = m.on == "vehicle" ? -1 : a.link_of(*body::segment_named(m.on));
    const bool hidden =
        std::find(m.hidden_from.begin(), m.hidden_from.end(), camera) != m.hidden_from.end();
    meshes_.push_back(
        {{renderer_.upload(mesh_assets.at(i)), placement, m.colour.cast<float>()}, link, hidden});
  }
  belts_ = scenes::belt_specs(scene, model, a);
  for (std::size_t i = 0; i < belts_.size(); ++i)
    belt_meshes_.push_back(renderer_.upload(render::Mesh{}));
}

render::Camera RunPainter::camera_for(const engine::PoseFrame& pose) const {
  render::Camera c;
  const Eigen::Vector3f target = centre_W_ + Eigen::Vector3f(0.15f, 0, 0);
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
  std::vector<render::Instance> items;
  for (std::size_t k = 0; k < segment_meshes_.size(); ++k)
    items.push_back({segment_meshes_[k], pose_matrix(pose.p_WScm_m[k], pose.q_WS[k]), kBody});
  // Interior faces are seen from their outside only, so cameras can look in through a panel
  // from behind it and see a box from every side.
  for (const Panel& p : interior_)
    if (p.face.normal_W.cast<float>().dot(camera.eye_W - p.face.point_W_m.cast<float>()) > 0)
      items.push_back(p.instance);
  for (const Attached& m : meshes_) {
    if (m.hidden) continue;
    render::Instance i = m.instance;
    if (m.link >= 0) i.model_W = pose_matrix(pose.p_WScm_m[m.link], pose.q_WS[m.link]) * i.model_W;
    items.push_back(i);
  }
  for (std::size_t b = 0; b < belts_.size(); ++b) {
    std::vector<Eigen::Vector3f> path;
    for (const engine::BeltPoint& p : belts_[b].points)
      path.push_back(point_W(p, pose).cast<float>());
    // The webbing lies flat on the body: its face turns toward the body's centre.
    const Eigen::Vector3f side = (centre_W_ - path.front()).normalized();
    renderer_.replace(belt_meshes_[b], render::ribbon_mesh(path, kWebbingWidthM, side));
    items.push_back({belt_meshes_[b], Eigen::Matrix4f::Identity(), kBelt});
  }
  std::vector<std::uint8_t> rgba = renderer_.draw(items, camera);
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
