#include "app/kinematic_sequence.h"

#include <algorithm>
#include <cstring>

#include "app/run_painter.h"
#include "render/png_writer.h"

namespace occsim::app {

std::vector<std::size_t> sequence_pose_indices(const std::vector<engine::PoseFrame>& poses,
                                               double span_s, int count) {
  std::vector<std::size_t> at;
  if (poses.empty() || count < 1) return at;
  const double t0 = poses.front().time_s;
  const double end = std::min(t0 + span_s, poses.back().time_s);
  for (int i = 0; i < count; ++i) {
    const double t = count == 1 ? t0 : t0 + (end - t0) * i / (count - 1);
    const auto later = std::lower_bound(
        poses.begin(), poses.end(), t,
        [](const engine::PoseFrame& p, double time_s) { return p.time_s < time_s; });
    std::size_t k = static_cast<std::size_t>(later - poses.begin());
    if (k == poses.size() || (k > 0 && t - poses[k - 1].time_s <= poses[k].time_s - t)) --k;
    at.push_back(k);
  }
  return at;
}

FrameSheet tile_frames(const std::vector<std::vector<std::uint8_t>>& frames, int width, int height,
                       int columns) {
  const std::size_t w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
  const std::size_t across = static_cast<std::size_t>(columns);
  const std::size_t rows = (frames.size() + across - 1) / across;
  FrameSheet sheet{std::vector<std::uint8_t>(across * w * rows * h * 4, 255), columns * width,
                   static_cast<int>(rows) * height};
  const std::size_t sheet_w = across * w;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const std::size_t x0 = (f % across) * w, y0 = (f / across) * h;
    for (std::size_t y = 0; y < h; ++y)
      std::memcpy(&sheet.rgba[((y0 + y) * sheet_w + x0) * 4], &frames[f][y * w * 4], w * 4);
  }
  return sheet;
}

FrameSheet kinematic_sequence_image(const SimulatedScene& s, int width, int height) {
  const std::vector<engine::PoseFrame>& poses = s.run.poses;
  const std::vector<std::size_t> at =
      sequence_pose_indices(poses, kSequenceSpan_s, kSequenceFrames);
  if (at.empty()) return {};
  // Framed from the pose at t = 0, as occsim run frames its camera presets.
  RunPainter painter(s.scene, load_scene_meshes(s.scene), s.assembly->model,
                     s.assembly->articulation, poses.front(), width, height, s.scene.render.camera);
  std::vector<std::vector<std::uint8_t>> frames;
  for (const std::size_t k : at) frames.push_back(painter.paint(poses[k]));
  return tile_frames(frames, width, height, kSequenceColumns);
}

void write_kinematic_sequence(const SimulatedScene& s, const std::string& path, int width,
                              int height) {
  const FrameSheet sheet = kinematic_sequence_image(s, width, height);
  if (!sheet.rgba.empty()) render::write_png(path, sheet.rgba, sheet.width, sheet.height);
}

}  // namespace occsim::app
