#include "render/renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "render/gl_context.h"
#include "render/gl_api.h"

namespace occsim::render {
namespace {

// Background: a light grey that prints well; the key light comes from above, in front and to
// the camera's side, the fill from the other side at a third of its strength.
constexpr float kBackground[3] = {0.93f, 0.94f, 0.96f};

const char* const kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 model;
uniform mat4 view_projection;
out vec3 world_position;
out vec3 world_normal;
void main() {
  vec4 p = model * vec4(position, 1.0);
  world_position = p.xyz;
  world_normal = mat3(model) * normal;
  gl_Position = view_projection * p;
}
)";

const char* const kFragmentShader = R"(#version 330 core
in vec3 world_position;
in vec3 world_normal;
uniform vec3 colour;
uniform vec3 eye;
uniform vec3 key_direction;
uniform vec3 fill_direction;
out vec4 fragment;
void main() {
  vec3 n = normalize(world_normal);
  vec3 v = normalize(eye - world_position);
  if (dot(n, v) < 0.0) n = -n;  // two-sided: belts and panels are seen from both sides
  vec3 l = normalize(-key_direction);
  vec3 f = normalize(-fill_direction);
  float diffuse = max(dot(n, l), 0.0) + 0.35 * max(dot(n, f), 0.0);
  float specular = pow(max(dot(n, normalize(l + v)), 0.0), 40.0);
  vec3 c = colour * (0.25 + 0.75 * diffuse) + 0.25 * specular;
  fragment = vec4(pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}
)";

GLuint compile(GLenum type, const char* source) {
  const GLuint shader = gl::CreateShader(type);
  gl::ShaderSource(shader, 1, &source, nullptr);
  gl::CompileShader(shader);
  GLint ok = 0;
  gl::GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    gl::GetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader does not compile: ") + log);
  }
  return shader;
}

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei count = 0;
};

void fill(GpuMesh& g, const Mesh& m) {
  std::vector<float> data;
  data.reserve(m.positions.size() * 6);
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    data.insert(data.end(), {m.positions[i].x(), m.positions[i].y(), m.positions[i].z(),
                             m.normals[i].x(), m.normals[i].y(), m.normals[i].z()});
  gl::BindVertexArray(g.vao);
  gl::BindBuffer(GL_ARRAY_BUFFER, g.vbo);
  gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
               GL_DYNAMIC_DRAW);
  gl::BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
  gl::BufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint32_t)), m.indices.data(),
               GL_DYNAMIC_DRAW);
  gl::EnableVertexAttribArray(0);
  gl::VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  gl::EnableVertexAttribArray(1);
  gl::VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  g.count = static_cast<GLsizei>(m.indices.size());
}

Eigen::Matrix4f look_at(const Camera& c) {
  const Eigen::Vector3f f = (c.target_W - c.eye_W).normalized();
  const Eigen::Vector3f s = f.cross(c.up_W).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(c.eye_W);
  m(1, 3) = -u.dot(c.eye_W);
  m(2, 3) = f.dot(c.eye_W);
  return m;
}

Eigen::Matrix4f perspective(float fov_y_deg, float aspect, float near_m, float far_m) {
  const float t = 1.0f / std::tan(0.5f * fov_y_deg * static_cast<float>(M_PI) / 180.0f);
  Eigen::Matrix4f p = Eigen::Matrix4f::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (far_m + near_m) / (near_m - far_m);
  p(2, 3) = 2 * far_m * near_m / (near_m - far_m);
  p(3, 2) = -1;
  return p;
}

// Returns true where the two would draw the same pixels.
bool same(const Instance& a, const Instance& b) {
  return a.mesh == b.mesh && a.model_W == b.model_W && a.colour == b.colour;
}

bool same(const Camera& a, const Camera& b) {
  return a.eye_W == b.eye_W && a.target_W == b.target_W && a.up_W == b.up_W &&
         a.fov_y_deg == b.fov_y_deg;
}

bool same(const std::vector<Instance>& a, const std::vector<Instance>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const Instance& x, const Instance& y) { return same(x, y); });
}

}  // namespace

struct Renderer::Impl {
  GlContext context;
  GLuint program = 0;
  std::vector<GpuMesh> meshes;
  // The backdrop the context keeps, what it was drawn from, and whether it is kept at all.
  bool has_backdrop = false;
  std::vector<Instance> backdrop;
  Camera backdrop_camera;
  Impl(int w, int h) : context(w, h) {}
  // Draws the instances with the program's uniforms set.
  void draw_instances(const std::vector<Instance>& instances, GLint model, GLint colour) const {
    for (const Instance& i : instances) {
      const GpuMesh& g = meshes[i.mesh];
      gl::UniformMatrix4fv(model, 1, GL_FALSE, i.model_W.data());
      gl::Uniform3fv(colour, 1, i.colour.data());
      gl::BindVertexArray(g.vao);
      gl::DrawElements(GL_TRIANGLES, g.count, GL_UNSIGNED_INT, nullptr);
    }
  }
};

Renderer::Renderer(int width, int height) : impl_(std::make_unique<Impl>(width, height)) {
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  impl_->program = gl::CreateProgram();
  gl::AttachShader(impl_->program, vs);
  gl::AttachShader(impl_->program, fs);
  gl::LinkProgram(impl_->program);
  GLint ok = 0;
  gl::GetProgramiv(impl_->program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("shader program does not link");
}

Renderer::~Renderer() = default;

int Renderer::width() const { return impl_->context.width(); }
int Renderer::height() const { return impl_->context.height(); }

int Renderer::upload(const Mesh& mesh) {
  GpuMesh g;
  gl::GenVertexArrays(1, &g.vao);
  gl::GenBuffers(1, &g.vbo);
  gl::GenBuffers(1, &g.ibo);
  fill(g, mesh);
  impl_->meshes.push_back(g);
  return static_cast<int>(impl_->meshes.size()) - 1;
}

void Renderer::replace(int id, const Mesh& mesh) {
  fill(impl_->meshes[id], mesh);
  for (const Instance& i : impl_->backdrop)
    if (i.mesh == id) impl_->has_backdrop = false;
}

Eigen::Matrix4f Renderer::view_projection(const Camera& camera) const {
  const float aspect = static_cast<float>(width()) / static_cast<float>(height());
  return perspective(camera.fov_y_deg, aspect, 0.05f, 50.0f) * look_at(camera);
}

std::vector<std::uint8_t> Renderer::draw(const std::vector<Instance>& backdrop,
                                         const std::vector<Instance>& instances,
                                         const Camera& camera) {
  Impl& r = *impl_;
  const bool on_backdrop =
      r.has_backdrop && same(camera, r.backdrop_camera) && same(backdrop, r.backdrop);
  if (on_backdrop)
    r.context.begin_frame_on_backdrop();
  else
    r.context.begin_frame(kBackground[0], kBackground[1], kBackground[2]);
  const GLuint p = r.program;
  gl::UseProgram(p);
  const Eigen::Matrix4f vp = view_projection(camera);
  gl::UniformMatrix4fv(gl::GetUniformLocation(p, "view_projection"), 1, GL_FALSE, vp.data());
  gl::Uniform3fv(gl::GetUniformLocation(p, "eye"), 1, camera.eye_W.data());
  // Key light from above, ahead of and beside the camera; fill from the opposite side.
  const Eigen::Vector3f view = (camera.target_W - camera.eye_W).normalized();
  const Eigen::Vector3f side = view.cross(camera.up_W).normalized();
  const Eigen::Vector3f key = (view - camera.up_W + 0.6f * side).normalized();
  const Eigen::Vector3f fill = (view - 0.3f * camera.up_W - 0.8f * side).normalized();
  gl::Uniform3fv(gl::GetUniformLocation(p, "key_direction"), 1, key.data());
  gl::Uniform3fv(gl::GetUniformLocation(p, "fill_direction"), 1, fill.data());
  const GLint model = gl::GetUniformLocation(p, "model");
  const GLint colour = gl::GetUniformLocation(p, "colour");
  if (!on_backdrop && !backdrop.empty()) {
    r.draw_instances(backdrop, model, colour);
    r.context.keep_backdrop();
    r.has_backdrop = true;
    r.backdrop = backdrop;
    r.backdrop_camera = camera;
  }
  r.draw_instances(instances, model, colour);
  return r.context.end_frame();
}

}  // namespace occsim::render
