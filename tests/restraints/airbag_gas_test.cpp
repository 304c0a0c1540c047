// The airbag's control-volume gas against closed forms: adiabatic compression of a closed bag,
// the orifice law in its choked and unchoked regimes, a rigid bag's choked blow-down, and the
// gas energy balance over an inflation with venting, leakage and a body's compression.
#include <doctest/doctest.h>

#include <cmath>

#include "restraints/airbag_gas.h"

namespace occsim::restraints {
namespace {

AirbagGasSpec closed_bag(double volume_m3) {
  AirbagGasSpec spec;
  spec.inflator_time_s = {};
  spec.inflator_mass_flow_kg_per_s = {};
  spec.inflator_temperature_K = {};
  spec.vent_area_m2 = 0;
  spec.leak_area_m2 = 0;
  spec.initial_volume_m3 = volume_m3;
  return spec;
}

TEST_CASE("a closed unvented bag compressed adiabatically keeps P V^gamma") {
  AirbagGas gas(closed_bag(0.06));
  AirbagGasState s = gas.initial_state();
  const double g = gas.spec().gas.gamma();
  const double invariant = gas.pressure_Pa(s) * std::pow(s.volume_m3, g);
  double worst = 0;
  const int n = 1000;
  for (int i = 1; i <= n; ++i) {  // squeezed to half and let out to 5/6, as by a body
    const double v = 0.06 * (1 - 0.5 * std::sin(M_PI * i / n * 0.8));
    gas.step(s, i * 1e-4, 1e-4, v);
    worst = std::max(worst, std::abs(gas.pressure_Pa(s) * std::pow(v, g) / invariant - 1));
  }
  // The bound, 0.1 %; the isentropic step keeps it to rounding.
  CHECK(worst < 1e-3);
  CHECK(gas.pressure_Pa(s) > 1.5 * gas.spec().ambient_pressure_Pa);
}

TEST_CASE("a closed bag offered more room than its gas fills hangs slack at ambient pressure") {
  // Squeezed to half, then offered twice its volume: the gas expands isentropically only back to
  // ambient pressure, where P V^gamma puts it at its first volume; fabric holds no suction.
  AirbagGas gas(closed_bag(0.06));
  AirbagGasState s = gas.initial_state();
  const double ambient_Pa = gas.spec().ambient_pressure_Pa;
  gas.step(s, 0, 1e-4, 0.03);
  CHECK(gas.pressure_Pa(s) > 2.5 * ambient_Pa);  // 2^1.4 = 2.64 times
  gas.step(s, 1e-4, 1e-4, 0.12);
  // To rounding: the ambient volume of the squeezed state is computed from it.
  CHECK(s.volume_m3 == doctest::Approx(0.06).epsilon(1e-12));
  CHECK(gas.pressure_Pa(s) == doctest::Approx(ambient_Pa).epsilon(1e-12));
  gas.step(s, 2e-4, 1e-4, 0.12);  // and stays there, slack, however much room is offered
  CHECK(s.volume_m3 == doctest::Approx(0.06).epsilon(1e-12));
}

TEST_CASE("the vent's mass flow follows the orifice law, choked and unchoked") {
  const GasProperties gas;
  const double g = gas.gamma(), R = gas.r_J_per_kg_K(), T = 600, Pa = 101325;
  const double Cd = 0.7, A = 0.002;
  SUBCASE("choked above the critical pressure ratio") {
    const double P = 3 * Pa;  // Pa / P = 0.33 < 0.528
    const double choked =
        Cd * A * P * std::sqrt(g / (R * T)) * std::pow(2 / (g + 1), (g + 1) / (2 * (g - 1)));
    CHECK(orifice_mass_flow_kg_per_s(gas, Cd, A, P, T, Pa) ==
          doctest::Approx(choked).epsilon(1e-9));
  }
  SUBCASE("unchoked below it: the isentropic nozzle's flow") {
    const double P = 1.3 * Pa, Q = Pa / P;
    const double flow =
        Cd * A * P *
        std::sqrt(2 * g / ((g - 1) * R * T) * (std::pow(Q, 2 / g) - std::pow(Q, (g + 1) / g)));
    CHECK(orifice_mass_flow_kg_per_s(gas, Cd, A, P, T, Pa) == doctest::Approx(flow).epsilon(1e-9));
  }
  SUBCASE("at a small pressure difference: Bernoulli's incompressible flow") {
    const double dP = 500, P = Pa + dP, rho = P / (R * T);
    // The compressible flow is below Bernoulli's by about (1/(2 gamma) + 1/2)... of dP/P: 0.5 %.
    CHECK(orifice_mass_flow_kg_per_s(gas, Cd, A, P, T, Pa) ==
          doctest::Approx(Cd * A * std::sqrt(2 * rho * dP)).epsilon(5e-3));
  }
  SUBCASE("continuous at the critical ratio, nothing at or below ambient") {
    const double critical = std::pow(2 / (g + 1), g / (g - 1));
    const double P = Pa / critical;
    CHECK(orifice_mass_flow_kg_per_s(gas, Cd, A, P * (1 + 1e-9), T, Pa) ==
          doctest::Approx(orifice_mass_flow_kg_per_s(gas, Cd, A, P * (1 - 1e-9), T, Pa))
              .epsilon(1e-6));
    CHECK(orifice_mass_flow_kg_per_s(gas, Cd, A, Pa, T, Pa) == 0);
    CHECK(orifice_mass_flow_kg_per_s(gas, Cd, A, 0.9 * Pa, T, Pa) == 0);
  }
}

TEST_CASE("a rigid bag blows down through a choked vent as the closed form says") {
  // Adiabatic choked discharge of a rigid volume: the gas left expands isentropically, so
  // P / P0 = (1 + (gamma - 1) / (2 gamma) k t)^(-2 gamma / (gamma - 1)),
  // k = gamma C R sqrt(T0) / V, C = Cd A sqrt(gamma / R) (2 / (gamma +
  // 1))^((gamma+1)/(2(gamma-1))).
  AirbagGasSpec spec = closed_bag(0.05);
  spec.ambient_pressure_Pa = 1000;  // stays choked down to 1.9 kPa
  spec.ambient_temperature_K = 500;
  spec.vent_area_m2 = 0.005;
  spec.vent_discharge_coefficient = 0.65;
  AirbagGas gas(spec);
  AirbagGasState s = gas.initial_state();
  // Start at 3 bar: scale the mass at 500 K.
  s.mass_kg *= 300;
  s.internal_energy_J *= 300;
  const GasProperties& p = spec.gas;
  const double g = p.gamma(), R = p.r_J_per_kg_K(), P0 = gas.pressure_Pa(s);
  const double C = spec.vent_discharge_coefficient * spec.vent_area_m2 * std::sqrt(g / R) *
                   std::pow(2 / (g + 1), (g + 1) / (2 * (g - 1)));
  const double k = g * C * R * std::sqrt(500.0) / 0.05;
  const double dt = 1e-5;
  for (int i = 0; i < 5000; ++i) gas.step(s, i * dt, dt, 0.05);
  const double t = 5000 * dt;
  const double expected = P0 * std::pow(1 + (g - 1) / (2 * g) * k * t, -2 * g / (g - 1));
  CHECK(gas.pressure_Pa(s) / P0 < 0.5);  // a real blow-down, not a few percent
  // Explicit steps of 1e-5 s against a time constant of about 0.3 s: 0.1 %.
  CHECK(gas.pressure_Pa(s) == doctest::Approx(expected).epsilon(1e-3));
}

TEST_CASE("the gas energy balance closes over an inflation with vents, leakage and a body") {
  AirbagGasSpec spec;  // the default inflator: 106 g at 800 K over 40 ms
  spec.leak_area_m2 = 0.0004;
  AirbagGas gas(spec);
  AirbagGasState s = gas.initial_state();
  const double u0 = s.internal_energy_J;
  const auto volume_at = [](double t) {  // unfolds over 30 ms, then a body presses in 20 L
    const double unfold = std::min(1.0, t / 0.03);
    const double press = t > 0.05 ? 0.02 * std::sin(M_PI * std::min(1.0, (t - 0.05) / 0.06)) : 0;
    return std::max(0.001, 0.12 * unfold) - press;
  };
  const double dt = 1e-4;
  double work_J = 0;  // trapezoid rule on P dV, from the states alone
  double p_last = gas.pressure_Pa(s), v_last = s.volume_m3;
  for (int i = 0; i < 1200; ++i) {
    gas.step(s, i * dt, dt, volume_at((i + 1) * dt));
    // The gas's own volume: while the inflator lags the unfolding, less than the room (no
    // suction: the bag hangs slack), and the work is done on that.
    const double p = gas.pressure_Pa(s), v = s.volume_m3;
    work_J += 0.5 * (p + p_last) * (v - v_last);
    p_last = p;
    v_last = v;
  }
  // The inflow's enthalpy from the table alone: cp T_in times the area under the mass flow.
  const double m_in = 0.5 * 5.0 * 0.005 + 0.5 * (5.0 + 2.5) * 0.02 + 0.5 * 2.5 * 0.015;
  const double h_in = spec.gas.cp_J_per_kg_K * 800 * m_in;
  CHECK(s.inflow_enthalpy_J == doctest::Approx(h_in).epsilon(1e-3));
  // The work the isentropic steps did is the integral of P dV the states give.
  CHECK(s.work_J == doctest::Approx(work_J).epsilon(1e-3));
  const double balance = s.internal_energy_J - u0 - (h_in - s.outflow_enthalpy_J - work_J);
  // The bound: 0.1 % of the energy that came in.
  CHECK(std::abs(balance) < 1e-3 * h_in);
  CHECK(s.outflow_enthalpy_J > 0.3 * h_in);  // the vents took a real share
}

}  // namespace
}  // namespace occsim::restraints
