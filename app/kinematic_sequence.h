// A run's kinematic sequence: the occupant at six instants, 0 to 200 ms in steps of 40 ms (evenly
// over a shorter run), each drawn as occsim run draws its frames (the scene's camera, the time and
// pulse caption) and tiled three across into one picture: what a validation report puts beside a
// test's films, and what a person looks at before trusting a number (docs/validation.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "app/simulated_scene.h"
#include "engine/simulation.h"

namespace occsim::app {

constexpr int kSequenceFrames = 6;
constexpr int kSequenceColumns = 3;
constexpr double kSequenceSpan_s = 0.2;
// A report's frame: a third of the 1280 x 720 of occsim run's, so that the sheet is 1920 x 720.
constexpr int kSequenceWidth = 640;
constexpr int kSequenceHeight = 360;

// Returns the indices into `poses` (in time order) of the poses nearest to `count` instants
// evenly spaced from the first pose's time over `span_s`, or up to the last pose's time when the
// run is shorter; the earlier pose where two are equally near; empty without poses.
std::vector<std::size_t> sequence_pose_indices(const std::vector<engine::PoseFrame>& poses,
                                               double span_s, int count);

// An image of frames tiled side by side: RGBA8, top row first, width x height pixels.
struct FrameSheet {
  std::vector<std::uint8_t> rgba;
  int width = 0, height = 0;
};

// Returns `frames` (each width x height RGBA8, top row first) tiled `columns` across, row after
// row: columns * width by rows * height pixels; the tiles past the last frame are white.
FrameSheet tile_frames(const std::vector<std::vector<std::uint8_t>>& frames, int width, int height,
                       int columns);

// Returns the run's kinematic sequence, frames of width x height tiled kSequenceColumns across;
// empty (0 x 0) for a run without poses.
FrameSheet kinematic_sequence_image(const SimulatedScene& s, int width, int height);

// Writes the run's kinematic sequence to `path` as a PNG, frames of width x height; nothing for a
// run without poses. Throws io::OutputError.
void write_kinematic_sequence(const SimulatedScene& s, const std::string& path, int width,
                              int height);

}  // namespace occsim::app
