// The memory a run's outputs take, estimated before the run starts, so that a scene whose
// channels would not fit is refused up front instead of running for hours into std::bad_alloc.
//
// A run holds every sample in memory until it ends (Channels, row-major doubles), then
// builds channels.csv as text. Per channel value that is 8 bytes recorded, 8 more while the crash
// group's filtered columns are appended (Channels::add_columns rebuilds the table once),
// kCsvBytesPerValue of text and kWorkingBytesPerValue of the filters' column copies; each kept
// pose (for frames and states.csv) holds a position and a quaternion per link, a position per
// drawn (belt) point, and their text:
//   bytes = samples * channels * (8 + 8 [crash] + kCsvBytesPerValue + kWorkingBytesPerValue)
//         + poses * (links * 7 + drawn points * 3) * (8 + kCsvBytesPerValue)
// samples = duration / (time step * steps per sample) + 1, poses likewise with steps per pose.
// Checked against the peak resident memory of frontal_belted (376 channels at 10 kHz): from
// 3 s to 6 s it grew by 411.6 MiB, i.e. 38.3 bytes per value; the law gives 38.
#pragma once

#include <cstddef>
#include <string>

#include "scenes/assembly.h"
#include "scenes/scene.h"

namespace occsim::app {

// Text per value in channels.csv and states.csv: 19.4 bytes measured on the frontal scenes'
// channels.csv (15.5 MB for 2002 rows x 403 columns), rounded up.
inline constexpr double kCsvBytesPerValue = 20;
// The remainder of the measured 38.3 bytes per value (see above): the filters' column copies.
inline constexpr double kWorkingBytesPerValue = 2;

// What the outputs of an assembled run hold.
struct OutputEstimate {
  double samples = 0;   // channel rows
  double channels = 0;  // columns recorded (the crash group's filtered ones come on top)
  double poses = 0;     // poses kept for frames and states.csv
  double bytes = 0;     // memory, by the law above
};

// Returns the estimate for an assembled scene (`crash`: the crash group's columns are added).
OutputEstimate estimate_outputs(const scenes::Assembly& a, bool crash);

// Returns the memory this process may use, in bytes: the smallest of the machine's physical
// memory, RLIMIT_AS and RLIMIT_DATA.
double memory_limit_bytes();

// Returns `bytes` as text with a binary unit ("23.4 GiB").
std::string bytes_text(double bytes);

// Throws scenes::InputError at sim.duration_s, giving the estimate and the limit, if the outputs
// would take more than `limit_bytes`.
void check_outputs_fit(const scenes::Scene& scene, const OutputEstimate& estimate,
                       double limit_bytes);

}  // namespace occsim::app
