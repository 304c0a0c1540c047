// Draws meshes off-screen with Blinn-Phong shading (a key and a fill light, a little ambient)
// on a light background, anti-aliased by FXAA, and returns the frame as RGBA8.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "render/mesh.h"

namespace occsim::render {

// A camera in the scene frame W (SAE axes: x forward, y right, z down).
struct Camera {
  Eigen::Vector3f eye_W{0, 3, 0};
  Eigen::Vector3f target_W{0, 0, 0};
  Eigen::Vector3f up_W{0, 0, -1};
  float fov_y_deg = 35;
};

// One mesh drawn with a pose and a colour.
struct Instance {
  int mesh = 0;                                           // id from Renderer::upload
  Eigen::Matrix4f model_W = Eigen::Matrix4f::Identity();  // mesh frame to W
  Eigen::Vector3f colour{0.8f, 0.8f, 0.8f};               // linear RGB 0..1
};

class Renderer {
 public:
  // Creates the GL context and shaders for width x height frames.
  Renderer(int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Uploads a mesh and returns its id.
  int upload(const Mesh& mesh);
  // Replaces the vertices of an uploaded mesh (belts change shape every frame).
  void replace(int id, const Mesh& mesh);
  // Returns the frame of the instances seen by the camera, rows top to bottom, RGBA8. The
  // backdrop's instances (a vehicle's interior from a camera riding with it) are drawn once and
  // kept as pixels and depths, and the next frames start from them while they and the camera
  // stay the same (a sixth of a crash frame's drawing, the interior's, done once); the others
  // are drawn every frame, in front of the backdrop or behind it as its depths say.
  std::vector<std::uint8_t> draw(const std::vector<Instance>& backdrop,
                                 const std::vector<Instance>& instances, const Camera& camera);
  // Returns the matrix taking W points to clip space for this camera (for tests: projections).
  Eigen::Matrix4f view_projection(const Camera& camera) const;
  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace occsim::render
