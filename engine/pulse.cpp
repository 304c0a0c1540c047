#include "engine/pulse.h"

#include <cmath>
#include <stdexcept>

#include "engine/csv_table.h"
#include "engine/linear_table.h"

namespace occsim::engine {
namespace {

double kmh_to_mps(double kmh) { return kmh / 3.6; }

// Returns the velocity change (m/s) of a table scaled by 1: trapezoidal integration.
double table_delta_v_mps(const PulseSpec& s) {
  double dv = 0;
  for (std::size_t i = 1; i < s.table_time_s.size(); ++i)
    dv -= 0.5 * (s.table_accel_g[i] + s.table_accel_g[i - 1]) *
          (s.table_time_s[i] - s.table_time_s[i - 1]) * kStandardGravity;
  return dv;
}

}  // namespace

Pulse::Pulse(const PulseSpec& spec) : spec_(spec) {
  const double v = kmh_to_mps(spec.speed_kmh);
  duration_s_ = spec.duration_s;
  switch (spec.shape) {
    case PulseShape::none:
      break;
    case PulseShape::half_sine:
      if (spec.crush_m > 0) duration_s_ = 2 * spec.crush_m / v;
      peak_g_ = M_PI * v / (2 * duration_s_) / kStandardGravity;
      break;
    case PulseShape::haversine:
      peak_g_ = 2 * v / duration_s_ / kStandardGravity;
      break;
    case PulseShape::trapezoid:
      peak_g_ = v / (duration_s_ - 0.5 * (spec.rise_s + spec.fall_s)) / kStandardGravity;
      break;
    case PulseShape::table: {
      duration_s_ = spec.table_time_s.back();
      const double dv = table_delta_v_mps(spec);
      table_scale_ = spec.scale_table_to_speed && dv != 0 ? v / dv : 1.0;
      for (double a : spec.table_accel_g) peak_g_ = std::max(peak_g_, -a * table_scale_);
      break;
    }
  }
}

double Pulse::delta_v_mps() const {
  if (spec_.shape == PulseShape::table) return table_scale_ * table_delta_v_mps(spec_);
  return spec_.shape == PulseShape::none ? 0 : kmh_to_mps(spec_.speed_kmh);
}

double Pulse::accel_g(double t_s) const {
  if (t_s < spec_.start_s) return t_s >= 0 ? -spec_.braking_g : 0;
  const double t = t_s - spec_.start_s;
  if (spec_.shape == PulseShape::none || t > duration_s_) return 0;
  const double T = duration_s_;
  switch (spec_.shape) {
    case PulseShape::half_sine:
      return -peak_g_ * std::sin(M_PI * t / T);
    case PulseShape::haversine: {
      const double s = std::sin(M_PI * t / T);
      return -peak_g_ * s * s;
    }
    case PulseShape::trapezoid: {
      if (t < spec_.rise_s) return -peak_g_ * t / spec_.rise_s;
      if (t > T - spec_.fall_s) return -peak_g_ * (T - t) / spec_.fall_s;
      return -peak_g_;
    }
    case PulseShape::table:
      return table_scale_ * linear_table_or_zero(spec_.table_time_s, spec_.table_accel_g, t);
    case PulseShape::none:
      break;
  }
  return 0;
}

PulseSpec read_pulse_table(const std::string& csv_text, const std::string& source) {
  PulseSpec s;
  s.shape = PulseShape::table;
  std::vector<std::vector<double>> table =
      read_csv_table(csv_text, source, {{"time_s", 0}, {"accel_g", 1000}});
  s.table_time_s = std::move(table[0]);
  s.table_accel_g = std::move(table[1]);
  return s;
}

}  // namespace occsim::engine
