// Off-screen frames: size, content, where the body lands, repeatability, a golden frame.
#include <doctest/doctest.h>
#include <png.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <filesystem>

#include "app/run_painter.h"
#include "engine/world.h"
#include "render/mesh.h"
#include "render/mesh_file.h"
#include "render/png_writer.h"
#include "scenes/assembly.h"
#include "scenes/scene_file.h"
#include "tests/test_support.h"

namespace occsim {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 180;
// The clear colour (0.93, 0.94, 0.96) as stored: the background is not gamma-corrected.
constexpr int kBackground[3] = {237, 240, 245};

// The standing p50 alone (no interior), posed as at t = 0 of a run.
struct Standing {
  scenes::Scene scene = scenes::parse_scene("[pulse]\nshape = \"none\"\n", "standing.toml", {});
  std::unique_ptr<scenes::Assembly> a = scenes::assemble(scene);
  engine::PoseFrame pose = engine::pose_of(a->world->state());
};

bool is_background(const std::vector<std::uint8_t>& rgba, int x, int y) {
  const std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * kWidth + x) * 4];
  return std::abs(p[0] - kBackground[0]) < 3 && std::abs(p[1] - kBackground[1]) < 3 &&
         std::abs(p[2] - kBackground[2]) < 3;
}

struct PixelBox {
  int x0 = kWidth, y0 = kHeight, x1 = -1, y1 = -1;
  int count = 0;
};

// Returns the box of non-background pixels below the caption band (the top 12 % of rows).
PixelBox drawn_box(const std::vector<std::uint8_t>& rgba) {
  PixelBox b;
  for (int y = kHeight * 12 / 100; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      if (!is_background(rgba, x, y)) {
        b.x0 = std::min(b.x0, x);
        b.x1 = std::max(b.x1, x);
        b.y0 = std::min(b.y0, y);
        b.y1 = std::max(b.y1, y);
        ++b.count;
      }
  return b;
}

// Returns the pixel box of the body's mesh vertices projected by the painter's camera.
PixelBox projected_box(const Standing& s, const app::RunPainter& painter) {
  const Eigen::Matrix4f vp = painter.renderer().view_projection(painter.camera_for(s.pose));
  PixelBox b;
  for (std::size_t k = 0; k < s.a->articulation.links.size(); ++k) {
    const render::Mesh m =
        render::solid_mesh(s.a->model.segment(s.a->articulation.links[k].segment).solid);
    for (const Eigen::Vector3f& v : m.positions) {
      const Eigen::Vector3f w =
          (s.pose.q_WS[k].cast<float>() * v) + s.pose.p_WScm_m[k].cast<float>();
      const Eigen::Vector4f c = vp * Eigen::Vector4f(w.x(), w.y(), w.z(), 1);
      const float px = (c.x() / c.w() * 0.5f + 0.5f) * kWidth;
      const float py = (1 - (c.y() / c.w() * 0.5f + 0.5f)) * kHeight;
      b.x0 = std::min(b.x0, static_cast<int>(std::floor(px)));
      b.x1 = std::max(b.x1, static_cast<int>(std::ceil(px)));
      b.y0 = std::min(b.y0, static_cast<int>(std::floor(py)));
      b.y1 = std::max(b.y1, static_cast<int>(std::ceil(py)));
    }
  }
  return b;
}

TEST_CASE("a rendered frame has the requested size and shows the body where its projection is") {
  Standing s;
  // (follow_top sees a standing body end-on, too small for the checks below.)
  for (const char* camera : {"side", "front", "follow_side"}) {
    CAPTURE(camera);
    app::RunPainter painter(s.scene, app::load_scene_meshes(s.scene), s.a->model, s.a->articulation,
                            s.pose, kWidth, kHeight, camera);
    const std::vector<std::uint8_t> rgba = painter.paint(s.pose);
    REQUIRE(rgba.size() == static_cast<std::size_t>(kWidth) * kHeight * 4);
    const PixelBox drawn = drawn_box(rgba);
    const PixelBox expected = projected_box(s, painter);
    // Not blank: a standing adult seen whole covers a few percent of the frame.
    CHECK(drawn.count > kWidth * kHeight / 100);
    // Inside the projection of the body's mesh, within 2 pixels of anti-aliased edges.
    CHECK(drawn.x0 >= expected.x0 - 2);
    CHECK(drawn.x1 <= expected.x1 + 2);
    CHECK(drawn.y0 >= expected.y0 - 2);
    CHECK(drawn.y1 <= expected.y1 + 2);
    // And filling it: the extreme vertices are drawn, to within the same 2 pixels.
    CHECK(drawn.x0 <= expected.x0 + 2);
    CHECK(drawn.y1 >= expected.y1 - 2);
  }
}

TEST_CASE("rendering the same state twice gives identical pixels") {
  Standing s;
  app::RunPainter painter(s.scene, app::load_scene_meshes(s.scene), s.a->model, s.a->articulation,
                          s.pose, kWidth, kHeight, "iso");
  CHECK(painter.paint(s.pose) == painter.paint(s.pose));
  app::RunPainter again(s.scene, app::load_scene_meshes(s.scene), s.a->model, s.a->articulation,
                        s.pose, kWidth, kHeight, "iso");
  CHECK(again.paint(s.pose) == painter.paint(s.pose));
}

TEST_CASE("frames drawn on the interior kept as a backdrop are the frames drawn whole") {
  // frontal_belted's occupant in its seat, unsettled, and the same with the head and upper torso
  // moved 60 mm forward: the seat and panel hide parts of the body from the side, so the kept
  // depths decide what shows.
  const scenes::Scene scene =
      scenes::read_scene_file(std::string(OCCSIM_SOURCE_DIR) + "/scenes/frontal_belted.toml", {});
  const std::unique_ptr<scenes::Assembly> a = scenes::assemble(scene);
  const engine::PoseFrame first = engine::pose_of(a->world->state());
  engine::PoseFrame moved = first;
  for (const body::Segment s : {body::Segment::head, body::Segment::upper_torso})
    moved.p_WScm_m[a->articulation.link_of(s)].x() += 0.06;
  const std::vector<render::Mesh> meshes = app::load_scene_meshes(scene);
  for (const char* camera : {"side", "iso"}) {
    CAPTURE(camera);
    app::RunPainter kept(scene, meshes, a->model, a->articulation, first, kWidth, kHeight, camera);
    const std::vector<std::uint8_t> at_first = kept.paint(first);  // draws the interior, keeps it
    const std::vector<std::uint8_t> on_backdrop = kept.paint(moved);
    app::RunPainter whole(scene, meshes, a->model, a->articulation, first, kWidth, kHeight, camera);
    CHECK(on_backdrop == whole.paint(moved));
    CHECK(on_backdrop != at_first);
    CHECK(kept.paint(first) == at_first);
  }
}

// Returns the RGB pixels of a PNG written by occsim.
std::vector<std::uint8_t> read_rgb_png(const std::string& path, int& w, int& h) {
  FILE* f = std::fopen(path.c_str(), "rb");
  REQUIRE(f != nullptr);
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_read_info(png, info);
  w = static_cast<int>(png_get_image_width(png, info));
  h = static_cast<int>(png_get_image_height(png, info));
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y) png_read_row(png, &rgb[static_cast<std::size_t>(y) * w * 3], nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(f);
  return rgb;
}

TEST_CASE("the standing body's side view matches the committed golden frame") {
  Standing s;
  app::RunPainter painter(s.scene, app::load_scene_meshes(s.scene), s.a->model, s.a->articulation,
                          s.pose, kWidth, kHeight, "side");
  const std::string out =
      (std::filesystem::temp_directory_path() / "occsim_golden_check.png").string();
  render::write_png(out, painter.paint(s.pose), kWidth, kHeight);
  int w = 0, h = 0, gw = 0, gh = 0;
  const std::vector<std::uint8_t> now = read_rgb_png(out, w, h);
  const std::vector<std::uint8_t> golden = read_rgb_png(
      std::string(OCCSIM_SOURCE_DIR) + "/tests/render/golden/standing_side_320x180.png", gw, gh);
  REQUIRE(w == gw);
  REQUIRE(h == gh);
  // llvmpipe is deterministic for a given Mesa build; across builds, rasterization rules and
  // rounding may move edge pixels. Allow 16 levels per channel on up to 0.5 % of the pixels.
  std::size_t off = 0;
  for (std::size_t i = 0; i < now.size(); i += 3)
    for (int c = 0; c < 3; ++c)
      if (std::abs(now[i + c] - golden[i + c]) > 16) {
        ++off;
        break;
      }
  CHECK(off <= now.size() / 3 / 200);
}

TEST_CASE("seat (OBJ) and interior (glTF) mesh files load through assimp") {
  for (const char* file : {"tests/render/meshes/seat.obj", "tests/render/meshes/interior.gltf"}) {
    CAPTURE(file);
    const render::Mesh m = render::load_mesh_file(std::string(OCCSIM_SOURCE_DIR) + "/" + file);
    // Boxes: 8 corners each, 12 triangles each (the seat has 4, the interior 4).
    CHECK(m.indices.size() == 4 * 12 * 3);
    CHECK(m.positions.size() == m.normals.size());
  }
  CHECK_THROWS_AS(render::load_mesh_file("/nonexistent/mesh.obj"), std::runtime_error);
}

}  // namespace
}  // namespace occsim
