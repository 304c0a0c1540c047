// A run's kinematic sequence (app/kinematic_sequence.h): the instants it picks, the tiling, and
// the picture written against the frames occsim run would draw of the same poses.
#include "app/kinematic_sequence.h"

#include <doctest/doctest.h>
#include <png.h>

#include <filesystem>
#include <iostream>

#include "app/run_painter.h"
#include "scenes/scene_file.h"

namespace occsim {
namespace {

std::vector<engine::PoseFrame> poses_every(double step_s, int count) {
  std::vector<engine::PoseFrame> poses(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) poses[static_cast<std::size_t>(i)].time_s = i * step_s;
  return poses;
}

using Indices = std::vector<std::size_t>;

TEST_CASE(
    "a kinematic sequence takes the poses nearest 0, 40, ... 200 ms, evenly over a shorter run") {
  // Poses every millisecond to 250 ms: exactly the six instants.
  CHECK(app::sequence_pose_indices(poses_every(0.001, 251), 0.2, 6) ==
        Indices{0, 40, 80, 120, 160, 200});
  // A 100 ms run: six instants over it.
  CHECK(app::sequence_pose_indices(poses_every(0.001, 101), 0.2, 6) ==
        Indices{0, 20, 40, 60, 80, 100});
  // Poses every 3 ms: the nearest (39, 81, 120, 159, 201 ms).
  CHECK(app::sequence_pose_indices(poses_every(0.003, 84), 0.2, 6) ==
        Indices{0, 13, 27, 40, 53, 67});
  // Halfway between two poses (binary fractions, exact): the earlier.
  CHECK(app::sequence_pose_indices(poses_every(0.25, 3), 1.0, 5) == Indices{0, 0, 1, 1, 2});
  CHECK(app::sequence_pose_indices({}, 0.2, 6).empty());
}

TEST_CASE("tiled frames sit at their row and column, and the tiles past the last are white") {
  // Three 2 x 1 frames, two across: a 4 x 2 sheet.
  const std::vector<std::vector<std::uint8_t>> frames = {std::vector<std::uint8_t>(8, 10),
                                                         std::vector<std::uint8_t>(8, 20),
                                                         std::vector<std::uint8_t>(8, 30)};
  const app::FrameSheet tiled = app::tile_frames(frames, 2, 1, 2);
  CHECK(tiled.width == 4);
  CHECK(tiled.height == 2);
  const std::vector<std::uint8_t>& sheet = tiled.rgba;
  REQUIRE(sheet.size() == 4 * 2 * 4);
  const int expected[2][4] = {{10, 10, 20, 20}, {30, 30, 255, 255}};
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 4; ++c)
        CHECK(sheet[static_cast<std::size_t>((y * 4 + x) * 4 + c)] == expected[y][x]);
}

TEST_CASE("a run's kinematic sequence is its poses drawn as occsim run draws them, three across") {
  // The standing p50 for 50 ms: poses every millisecond, so the instants are 0, 10, ... 50 ms.
  app::SimulatedScene s = app::simulate_scene(
      scenes::parse_scene("[sim]\nduration_s = 0.05\n[pulse]\nshape = \"none\"\n", "standing.toml",
                          {}),
      [] { return false; }, std::cerr);
  constexpr int kW = 96, kH = 54;
  const app::FrameSheet drawn = app::kinematic_sequence_image(s, kW, kH);
  const std::vector<std::uint8_t>& sheet = drawn.rgba;
  const int sheet_w = drawn.width, sheet_h = drawn.height;
  REQUIRE(sheet_w == 3 * kW);
  REQUIRE(sheet_h == 2 * kH);
  REQUIRE(sheet.size() == static_cast<std::size_t>(sheet_w) * sheet_h * 4);
  // Each tile is the frame occsim run draws of its pose (rendering is repeatable to the pixel).
  const std::vector<engine::PoseFrame>& poses = s.run.poses;
  const Indices at = app::sequence_pose_indices(poses, app::kSequenceSpan_s, app::kSequenceFrames);
  CHECK(poses[at[5]].time_s == doctest::Approx(0.05));
  app::RunPainter painter(s.scene, {}, s.assembly->model, s.assembly->articulation, poses.front(),
                          kW, kH, s.scene.render.camera);
  for (std::size_t f = 0; f < at.size(); ++f) {
    const std::vector<std::uint8_t> frame = painter.paint(poses[at[f]]);
    const std::size_t x0 = (f % 3) * kW, y0 = (f / 3) * kH;
    bool same = true;
    for (std::size_t y = 0; y < kH; ++y)
      same = same && std::equal(&frame[y * kW * 4], &frame[(y + 1) * kW * 4],
                                &sheet[((y0 + y) * static_cast<std::size_t>(sheet_w) + x0) * 4]);
    CHECK_MESSAGE(same, "tile " << f);
  }
  // The PNG written holds the sheet (read back through libpng; RGB, so alpha reads 255).
  const std::string path =
      (std::filesystem::temp_directory_path() / "occsim_kinematic_sequence.png").string();
  app::write_kinematic_sequence(s, path, kW, kH);
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  REQUIRE(png_image_begin_read_from_file(&image, path.c_str()));
  image.format = PNG_FORMAT_RGBA;
  std::vector<std::uint8_t> read(PNG_IMAGE_SIZE(image));
  REQUIRE(png_image_finish_read(&image, nullptr, read.data(), 0, nullptr));
  CHECK(image.width == static_cast<png_uint_32>(sheet_w));
  CHECK(image.height == static_cast<png_uint_32>(sheet_h));
  CHECK(read == sheet);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace occsim
