#include "app/run_scenery.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>

#include "app/states_file.h"
#include "body/solid_samples.h"
#include "restraints/impactor.h"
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
const Eigen::Vector3f kAirbag(0.92f, 0.92f, 0.88f);  // undyed nylon fabric
const Eigen::Vector3f kImpactor(0.35f, 0.36f, 0.40f);  // steel
// An unbounded plane is drawn as a square of this half size around its point.
constexpr float kUnboundedHalfSizeM = 1.2f;
constexpr float kWebbingWidthM = 0.048f;

Eigen::Matrix4f pose_matrix(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) = q.toRotationMatrix().cast<float>();
  m.block<3, 1>(0, 3) = p.cast<float>();
  return m;
}

Eigen::Vector3d point_W(const restraints::BeltPoint& p, const engine::PoseFrame& pose) {
  if (p.link < 0) return p.p_m;
  return pose.p_WScm_m[p.link] + pose.q_WS[p.link] * p.p_m;
}

}  // namespace

RunScenery run_scenery(const scenes::Scene& scene, const std::vector<render::Mesh>& mesh_assets,
                       const body::BodyModel& model, const engine::Articulation& a,
                       const engine::PoseFrame& first) {
  RunScenery s;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : first.p_WScm_m) centre += p;
  s.centre_W = (centre / static_cast<double>(first.p_WScm_m.size())).cast<float>();
  for (std::size_t k = 0; k < a.links.size(); ++k) {
    const body::Segment segment = a.links[k].segment;
    s.pieces.push_back({SceneryPiece::Kind::segment,
                        std::string(body::name_of(segment)),
                        render::solid_mesh(model.segment(segment).solid),
                        kBody,
                        static_cast<int>(k),
                        Eigen::Matrix4f::Identity(),
                        {},
                        {},
                        {}});
  }
  for (const scenes::SurfaceSpec& spec : scene.surfaces) {
    if (!spec.drawn) continue;
    const bool seat = spec.name.rfind("seat", 0) == 0;
    int face_number = 0;
    for (const engine::ContactFace& f :
         scenes::contact_surface(scenes::surface_on_track(scene, spec)).faces) {
      const Eigen::Vector3f n = f.normal_W.cast<float>();
      const Eigen::Vector3f u = f.u_W.cast<float>();
      const Eigen::Vector3f v = n.cross(u);
      const bool bounded = f.half_size_m.x() > 0;
      const float hu = bounded ? static_cast<float>(f.half_size_m.x()) : kUnboundedHalfSizeM;
      const float hv = bounded ? static_cast<float>(f.half_size_m.y()) : kUnboundedHalfSizeM;
      const Eigen::Vector3f p = f.point_W_m.cast<float>();
      s.pieces.push_back({SceneryPiece::Kind::interior,
                          spec.name + "_" + std::to_string(face_number++),
                          render::rectangle_mesh(p, hu * u, hv * v, n),
                          seat ? kSeat : kInterior,
                          -1,
                          Eigen::Matrix4f::Identity(),
                          n,
                          p,
                          {}});
    }
  }
  for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
    const scenes::MeshSpec& m = scene.meshes[i];
    Eigen::Matrix4f placement = Eigen::Matrix4f::Identity();
    placement.block<3, 3>(0, 0) =
        (scenes::orientation_from_roll_pitch_yaw(m.rotation_rad) * m.scale).cast<float>();
    placement.block<3, 1>(0, 3) = m.position_m.cast<float>();
    const int link = m.on == "vehicle" ? -1 : a.link_of(*body::segment_named(m.on));
    s.pieces.push_back({SceneryPiece::Kind::mesh,
                        std::filesystem::path(m.file).stem().string(),
                        mesh_assets.at(i),
                        m.colour.cast<float>(),
                        link,
                        placement,
                        {},
                        {},
                        m.hidden_from});
  }
  s.belts = scenes::belt_specs(scene, model, a);
  s.webbing_width_m = kWebbingWidthM;
  s.belt_colour = kBelt;
  s.airbags = scene.airbags;
  for (const engine::Link& l : a.links) s.link_solids.push_back(model.segment(l.segment).solid);
  s.airbag_colour = kAirbag;
  if (scene.impactor.enabled) {
    s.has_impactor = true;
    const double radius_m = 0.5 * scene.impactor.face_diameter_m;
    s.impactor_mesh = render::solid_mesh(
        body::EllipticalCylinder{radius_m, radius_m,
                                 restraints::kImpactorDrawnLength * 2 * radius_m},
        48);
    s.impactor_colour = kImpactor;
  }
  s.drawn_points = drawn_point_count(scene);
  return s;
}

std::optional<Eigen::Matrix4f> impactor_placement_W(const RunScenery& scenery,
                                                    const engine::PoseFrame& pose) {
  const std::size_t n = scenery.drawn_points;
  if (!scenery.has_impactor || pose.drawn_points_W.size() != n) return std::nullopt;
  const Eigen::Vector3d& face = pose.drawn_points_W[n - 2];
  const Eigen::Vector3d& arm = pose.drawn_points_W[n - 1];
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), face - arm)
                            .toRotationMatrix()
                            .cast<float>();
  m.block<3, 1>(0, 3) = (0.5 * (face + arm)).cast<float>();
  return m;
}

restraints::AirbagEllipsoid airbag_at(const RunScenery& scenery, std::size_t b,
                                      const engine::PoseFrame& pose) {
  return restraints::airbag_ellipsoid(scenery.airbags.at(b).shape, pose.time_s);
}

std::vector<render::RibbonSpan> webbing_spans(const RunScenery& scenery, std::size_t b,
                                              const engine::PoseFrame& pose) {
  const std::vector<restraints::BeltPoint>& points = scenery.belts.at(b).points;
  // Where the run put the points (ridden, sunk), else where the scene routes them.
  std::size_t first = 0;
  for (std::size_t i = 0; i < b; ++i) first += scenery.belts[i].points.size();
  const bool drawn = pose.drawn_points_W.size() == scenery.drawn_points;
  const auto at = [&](std::size_t i) -> Eigen::Vector3f {
    return (drawn ? pose.drawn_points_W[first + i] : point_W(points[i], pose)).cast<float>();
  };
  // The webbing lies flat on the body: its face turns toward the body's centre.
  const Eigen::Vector3f side = (scenery.centre_W - at(0)).normalized();
  std::vector<render::RibbonSpan> spans;
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    spans.push_back(render::ribbon_span(at(i), at(i + 1), side));
  return spans;
}

render::Mesh airbag_mesh(const RunScenery& scenery, std::size_t b, const engine::PoseFrame& pose) {
  const restraints::AirbagEllipsoid e = airbag_at(scenery, b, pose);
  if (e.semi_axes_m.x() <= 0) return {};
  const Eigen::Vector3d& axes = e.semi_axes_m;
  render::Mesh m = render::solid_mesh(body::Ellipsoid{axes.x(), axes.y(), axes.z()}, 48);
  std::vector<Eigen::Matrix3d> R_SW;
  for (const Eigen::Quaterniond& q : pose.q_WS) R_SW.push_back(q.toRotationMatrix().transpose());
  const auto inside = [&](const Eigen::Vector3d& p_W) {
    for (std::size_t k = 0; k < scenery.link_solids.size(); ++k)
      if (body::solid_contains(scenery.link_solids[k], R_SW[k] * (p_W - pose.p_WScm_m[k])))
        return true;
    return false;
  };
  bool dented = false;
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Eigen::Vector3d p_W = e.centre_W_m + e.R_WB * m.positions[i].cast<double>();
    Eigen::Vector3d out_W = e.R_WB * m.normals[i].cast<double>();
    m.positions[i] = p_W.cast<float>();
    m.normals[i] = out_W.cast<float>();
    if (!inside(p_W)) continue;
    // Bisect for the depth along -normal where the vertex leaves the body (at most the bag's
    // depth: a vertex that never leaves stays at that depth).
    double lo = 0, hi = 2 * axes.maxCoeff();
    for (int it = 0; it < 14; ++it) {
      const double mid = 0.5 * (lo + hi);
      (inside(p_W - mid * out_W) ? lo : hi) = mid;
    }
    m.positions[i] = (p_W - hi * out_W).cast<float>();
    dented = true;
  }
  if (!dented) return m;
  // Smooth normals again from the triangles around each vertex (weighted by area).
  for (Eigen::Vector3f& n : m.normals) n.setZero();
  std::vector<Eigen::Vector3f> sum(m.positions.size(), Eigen::Vector3f::Zero());
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const std::uint32_t i0 = m.indices[t], i1 = m.indices[t + 1], i2 = m.indices[t + 2];
    const Eigen::Vector3f n =
        (m.positions[i1] - m.positions[i0]).cross(m.positions[i2] - m.positions[i0]);
    for (std::uint32_t i : {i0, i1, i2}) sum[i] += n;
  }
  for (std::size_t i = 0; i < sum.size(); ++i)
    m.normals[i] = sum[i].squaredNorm() > 0 ? sum[i].normalized() : m.normals[i];
  return m;
}

Eigen::Matrix4f placement_W(const SceneryPiece& piece, const engine::PoseFrame& pose) {
  if (piece.link < 0) return piece.placement;
  return pose_matrix(pose.p_WScm_m[piece.link], pose.q_WS[piece.link]) * piece.placement;
}

}  // namespace occsim::app
