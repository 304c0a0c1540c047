// The head's response in the frame of a sled test's records (the NBDL volunteer data,
// assets/validation/nbdl/README.md): x forward, z up, rotation about y positive in flexion (the
// head pitching forward) and relative to the sled, displacements of the head's centre of
// gravity relative to T1 (both from where they were at the start of the run, along the sled's
// axes), accelerations of the head's centre of gravity relative to the ground (the sled's own
// deceleration added), without gravity. The records say so themselves: in all seven tests the
// head's accelerations integrated twice (less the sled's in x) give the head's displacement
// plus T1's within 2 mm at 100, 150 and 200 ms, and its angular acceleration integrated twice
// its rotation within 4 degrees (docs/validation.md). From the run's SAE channels (x forward,
// z down; t1 the neck joint's centre, the point a T1 drive moves):
//   head_x_accel_g = CFC180(head_ax_mps2 / g + vehicle_ax_unfiltered_g)
//   head_z_accel_g = -CFC180(head_az_mps2) / g
//   head_y_angular_accel_rad_s2 = -d/dt CFC180(head_wy_rad_s)   (central differences)
//   head_x_disp_mm = 1000 (head_x_m - t1_x_m),   head_z_disp_mm = -1000 (head_z_m - t1_z_m)
//   head_y_rotation_deg = atan2(x'_z, x'_x),  x' = R(t) R(0)^T x (the head's turn since t = 0)
// CFC 180 as SAE J211 filters head kinematics for angular data and the records show no content
// above it at their 2 kHz.
#pragma once

#include <vector>

#include "channels/channels.h"
#include "channels/summary_value.h"

namespace occsim::post {

// Adds those six channels to `c` and returns head_rotation_peak_deg, head_rotation_peak_time_ms
// and head_x_accel_min_g, and with a T1 drive's channels how closely T1 followed its motion
// (t1_drive_error_max_mm, t1_drive_error_max_deg); adds nothing (and returns nothing) without
// the head's segment and T1 channels.
std::vector<SummaryValue> add_head_response_channels(Channels& c);

}  // namespace occsim::post
