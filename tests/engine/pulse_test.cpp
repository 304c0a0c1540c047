// Crash pulses against their closed forms: velocity change, crush, braking, table files.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/pulse.h"

namespace occsim::engine {
namespace {

// Returns the velocity change (m/s) of a pulse by midpoint integration over [0, end].
double integrated_delta_v(const Pulse& p, double end_s) {
  double dv = 0;
  for (double t = 0.5e-6; t < end_s; t += 1e-6) dv -= p.accel_g(t) * kStandardGravity * 1e-6;
  return dv;
}

TEST_CASE("a half-sine set by speed and crush stops the vehicle over that crush") {
  PulseSpec s;
  s.shape = PulseShape::half_sine;
  s.speed_kmh = 56;
  s.crush_m = 0.665;
  const Pulse p(s);
  const double v = 56 / 3.6;
  // T = 2 d / v and A = pi v / (2 T) (the crash reference: about 85 ms and 29 g).
  CHECK(p.duration_s() == doctest::Approx(2 * 0.665 / v));
  CHECK(p.peak_g() == doctest::Approx(M_PI * v / (2 * p.duration_s()) / kStandardGravity));
  CHECK(p.duration_s() == doctest::Approx(0.0855).epsilon(0.01));
  CHECK(p.peak_g() == doctest::Approx(29.1).epsilon(0.01));
  // Midpoint integration with 1 us steps: relative error ~1e-9.
  CHECK(integrated_delta_v(p, 0.2) == doctest::Approx(v).epsilon(1e-6));
  CHECK(p.accel_g(p.duration_s() + 1e-3) == 0);
}

TEST_CASE("haversine, trapezoid and scaled table pulses all deliver their velocity change") {
  PulseSpec hav;
  hav.shape = PulseShape::haversine;
  hav.speed_kmh = 40;
  hav.duration_s = 0.09;
  PulseSpec trap;
  trap.shape = PulseShape::trapezoid;
  trap.speed_kmh = 40;
  trap.duration_s = 0.08;
  trap.rise_s = 0.01;
  trap.fall_s = 0.02;
  PulseSpec table;
  table.shape = PulseShape::table;
  table.speed_kmh = 40;
  table.table_time_s = {0, 0.02, 0.06, 0.08};
  table.table_accel_g = {0, -10, -12, 0};
  for (const PulseSpec& s : {hav, trap, table}) {
    CAPTURE(static_cast<int>(s.shape));
    CHECK(integrated_delta_v(Pulse(s), 0.2) == doctest::Approx(40 / 3.6).epsilon(1e-6));
    CHECK(Pulse(s).delta_v_mps() == doctest::Approx(40 / 3.6).epsilon(1e-12));
  }
}

TEST_CASE("pre-crash braking decelerates the vehicle before the crash pulse starts") {
  PulseSpec s;
  s.shape = PulseShape::half_sine;
  s.speed_kmh = 40;
  s.duration_s = 0.08;
  s.braking_g = 0.8;
  s.start_s = 0.3;
  const Pulse p(s);
  CHECK(p.accel_g(0.1) == -0.8);
  CHECK(p.accel_g(0.3 + 0.04) == doctest::Approx(-p.peak_g()));
  CHECK(p.accel_g(-0.1) == 0);
}

TEST_CASE("a pulse table must have the header time_s,accel_g and increasing times") {
  CHECK_THROWS_WITH(read_pulse_table("t,a\n0,0\n", "p.csv"),
                    "p.csv:1: \"t,a\" is not a row time_s,accel_g (allowed: two numbers, "
                    "|accel_g| <= 1000)");
  CHECK_THROWS_WITH(read_pulse_table("time_s,accel_g\n0,0\n0.01,-5\n0.01,-6\n", "p.csv"),
                    "p.csv:4: time 0.010000 s does not increase (allowed: increasing times)");
  const PulseSpec ok = read_pulse_table("# comment\ntime_s,accel_g\n0,0\n0.01,-5\n", "p.csv");
  CHECK(ok.table_accel_g.back() == -5);
}

}  // namespace
}  // namespace occsim::engine
