#include "post/head_response.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "post/cfc_filter.h"
#include "post/recorded_quaternion.h"

namespace occsim::post {
namespace {

constexpr double kStandardGravity_mps2 = 9.80665;
constexpr double kCfc = 180;

}  // namespace

std::vector<SummaryValue> add_head_response_channels(Channels& c) {
  const std::vector<double> t = c.column_values("time_s");
  const char* needed[] = {
      "head_x_m", "head_z_m",      "head_qw",      "head_qx",      "head_qy",
      "head_qz",  "head_wy_rad_s", "head_ax_mps2", "head_az_mps2", "vehicle_ax_unfiltered_g",
      "t1_x_m",   "t1_z_m"};
  std::vector<std::vector<double>> in;
  for (const char* n : needed) {
    in.push_back(c.column_values(n));
    if (in.back().empty() || t.size() < 3) return {};
  }
  const std::size_t n = t.size();
  const double T = t[1] - t[0];
  std::vector<double> ax = cfc_filter(in[7], T, kCfc), az = cfc_filter(in[8], T, kCfc);
  const std::vector<double> wy = cfc_filter(in[6], T, kCfc);
  std::vector<double> alpha(n), dx(n), dz(n), rotation(n);
  const RecordedQuaternion q0_inverse{in[2][0], -in[3][0], -in[4][0], -in[5][0]};
  for (std::size_t i = 0; i < n; ++i) {
    ax[i] = ax[i] / kStandardGravity_mps2 + in[9][i];
    az[i] = -az[i] / kStandardGravity_mps2;
    const std::size_t lo = i > 0 ? i - 1 : i, hi = i + 1 < n ? i + 1 : i;
    alpha[i] = -(wy[hi] - wy[lo]) / (t[hi] - t[lo]);
    dx[i] = 1e3 * (in[0][i] - in[10][i]);
    dz[i] = -1e3 * (in[1][i] - in[11][i]);
    // x' = R x: the first column of the turn's rotation matrix.
    const auto R = rotation_WS(product({in[2][i], in[3][i], in[4][i], in[5][i]}, q0_inverse));
    rotation[i] = std::atan2(R[2][0], R[0][0]) * 180 / M_PI;
  }
  const std::size_t peak = static_cast<std::size_t>(
      std::max_element(rotation.begin(), rotation.end()) - rotation.begin());
  const double ax_min = *std::min_element(ax.begin(), ax.end());
  c.add_columns({{"head_x_accel_g", std::move(ax)},
                 {"head_z_accel_g", std::move(az)},
                 {"head_y_angular_accel_rad_s2", std::move(alpha)},
                 {"head_x_disp_mm", std::move(dx)},
                 {"head_z_disp_mm", std::move(dz)},
                 {"head_y_rotation_deg", rotation}});
  std::vector<SummaryValue> s = {{"head_rotation_peak_deg", rotation[peak]},
                                 {"head_rotation_peak_time_ms", 1e3 * t[peak]},
                                 {"head_x_accel_min_g", ax_min}};
  for (const char* unit : {"mm", "deg"}) {
    const std::vector<double> e = c.column_values(std::string("t1_drive_error_") + unit);
    if (!e.empty())
      s.push_back(
          {std::string("t1_drive_error_max_") + unit, *std::max_element(e.begin(), e.end())});
  }
  return s;
}

}  // namespace occsim::post
