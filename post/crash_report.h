// Crash post-processing: SAE J211 filtered channels and the injury criteria of summary.json,
// from a run recorded with the crash channel group at 10 kHz or more.
//
// Filters (CFC): head and pelvis accelerations and neck/lumbar forces 1000, neck/lumbar moments
// and femur forces 600, chest (upper torso) and mid-spine (T8) accelerations, chest deflection
// and force 180, belt forces and the vehicle pulse 60. Accelerations are what accelerometers fixed
// in the segments would read (inertial, segment axes, without the 1 g of gravity); section loads
// are what the proximal side exerts on the head (upper neck) or on the body above the lumbar joint,
// in that segment's axes: Fz > 0 is tension, My > 0 flexion. Femur forces are mid-shaft section
// loads along the thigh's axis, tension positive (J211); femur_force_peak_kN is the peak
// compression.
#pragma once

#include <vector>

#include "channels/channels.h"
#include "channels/summary_value.h"

namespace occsim::post {

// Adds the filtered crash channels to `c` (belt channels are filtered in place) and returns the
// crash summary values: HIC15/36, head, chest and T8 3 ms, BrIC (the head's angular velocity
// about its own axes at CFC 60), peaks, excursions, belt peaks, neck loads and Nij with Hybrid
// III 50th male intercepts.
std::vector<SummaryValue> add_crash_channels(Channels& c);

}  // namespace occsim::post
