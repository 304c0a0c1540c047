// Vehicle deceleration pulses: the vehicle's x acceleration in SAE axes (negative while it
// decelerates), set by the velocity change. Time 0 is the start of the recorded run; an optional
// pre-crash braking phase [0, start_s) precedes the crash pulse, which begins at start_s.
#pragma once

#include <string>
#include <vector>

namespace occsim::engine {

inline constexpr double kStandardGravity = 9.80665;  // m/s^2 per g

enum class PulseShape { none, half_sine, haversine, trapezoid, table };

struct PulseSpec {
  PulseShape shape = PulseShape::none;
  double speed_kmh = 0;               // velocity change of the crash pulse
  double duration_s = 0;              // crash pulse length (half-sine: or from crush_m)
  double crush_m = 0;                 // half-sine only: vehicle crush; duration = 2 crush / speed
  double rise_s = 0;                  // trapezoid: onset time
  double fall_s = 0;                  // trapezoid: decay time
  std::vector<double> table_time_s;   // table: samples (from the crash start)
  std::vector<double> table_accel_g;  // table: vehicle x acceleration
  bool scale_table_to_speed = true;   // table: scale so that its velocity change is speed_kmh
  double braking_g = 0;               // pre-crash braking deceleration (positive number)
  double start_s = 0;                 // crash start; braking acts over [0, start_s)
};

class Pulse {
 public:
  Pulse() = default;
  // Builds the pulse of a valid spec.
  explicit Pulse(const PulseSpec& spec);
  // Returns the vehicle's x acceleration in g at time t (s).
  double accel_g(double t_s) const;
  // Returns the peak deceleration of the crash pulse (g, positive).
  double peak_g() const { return peak_g_; }
  // Returns the velocity change of the crash pulse (m/s, positive for a deceleration).
  double delta_v_mps() const;
  // Returns the crash pulse's length (s).
  double duration_s() const { return duration_s_; }

 private:
  PulseSpec spec_;
  double peak_g_ = 0;
  double duration_s_ = 0;
  double table_scale_ = 1;
};

// Returns a tabulated pulse read from CSV text with the header "time_s,accel_g"; throws
// std::runtime_error naming the line for anything else.
PulseSpec read_pulse_table(const std::string& csv_text, const std::string& source);

}  // namespace occsim::engine
