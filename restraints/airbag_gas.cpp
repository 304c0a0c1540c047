#include "restraints/airbag_gas.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "engine/linear_table.h"

namespace occsim::restraints {

double orifice_mass_flow_kg_per_s(const GasProperties& gas, double Cd, double area_m2,
                                  double pressure_Pa, double temperature_K,
                                  double ambient_pressure_Pa) {
  if (pressure_Pa <= ambient_pressure_Pa || area_m2 <= 0) return 0;
  const double g = gas.gamma();
  const double critical = std::pow(2 / (g + 1), g / (g - 1));
  const double Q = std::max(ambient_pressure_Pa / pressure_Pa, critical);
  const double rho = pressure_Pa / (gas.r_J_per_kg_K() * temperature_K);
  return Cd * area_m2 * rho * std::pow(Q, 1 / g) *
         std::sqrt(2 * gas.cp_J_per_kg_K * temperature_K * (1 - std::pow(Q, (g - 1) / g)));
}

AirbagGas::AirbagGas(AirbagGasSpec spec) : spec_(std::move(spec)) {}

AirbagGasState AirbagGas::initial_state() const {
  AirbagGasState s;
  s.volume_m3 = spec_.initial_volume_m3;
  s.mass_kg = spec_.ambient_pressure_Pa * s.volume_m3 /
              (spec_.gas.r_J_per_kg_K() * spec_.ambient_temperature_K);
  s.internal_energy_J = s.mass_kg * spec_.gas.cv_J_per_kg_K * spec_.ambient_temperature_K;
  return s;
}

double AirbagGas::temperature_K(const AirbagGasState& s) const {
  return s.internal_energy_J / (s.mass_kg * spec_.gas.cv_J_per_kg_K);
}

double AirbagGas::pressure_Pa(const AirbagGasState& s) const {
  return s.mass_kg * spec_.gas.r_J_per_kg_K() * temperature_K(s) / s.volume_m3;
}

void AirbagGas::flow(AirbagGasState& s, double t_since_fire_s, double dt_s) const {
  const GasProperties& gas = spec_.gas;
  const double T = temperature_K(s);
  const double P = pressure_Pa(s);
  const double Pa = spec_.ambient_pressure_Pa;
  double vent = orifice_mass_flow_kg_per_s(gas, spec_.vent_discharge_coefficient,
                                           spec_.vent_area_m2, P, T, Pa);
  double leak = orifice_mass_flow_kg_per_s(gas, 1.0, spec_.leak_area_m2, P, T, Pa);
  if ((vent + leak) * dt_s > 0.5 * s.mass_kg) {  // an explicit step may not empty the bag
    const double scale = 0.5 * s.mass_kg / ((vent + leak) * dt_s);
    vent *= scale;
    leak *= scale;
  }
  const double t_mid = t_since_fire_s + dt_s / 2;
  const double inflow =
      engine::linear_table_or_zero(spec_.inflator_time_s, spec_.inflator_mass_flow_kg_per_s, t_mid);
  const double T_in =
      engine::linear_table_clamped(spec_.inflator_time_s, spec_.inflator_temperature_K, t_mid);
  const double m_out = (vent + leak) * dt_s;
  const double h_in = inflow * dt_s * gas.cp_J_per_kg_K * T_in;
  const double h_out = m_out * gas.cp_J_per_kg_K * T;
  s.mass_kg += inflow * dt_s - m_out;
  s.internal_energy_J += h_in - h_out;
  s.inflow_enthalpy_J += h_in;
  s.outflow_enthalpy_J += h_out;
  s.vent_flow_kg_per_s = vent;
  s.leak_flow_kg_per_s = leak;
  s.inflow_kg_per_s = inflow;
}

void AirbagGas::step(AirbagGasState& s, double t_since_fire_s, double dt_s, double room_m3) const {
  const double ambient_Pa = spec_.ambient_pressure_Pa;
  const double slack_m3 = s.volume_m3 * std::pow(std::max(pressure_Pa(s), ambient_Pa) / ambient_Pa,
                                                 1 / spec_.gas.gamma());
  const double volume_m3 = std::min(room_m3, std::max(slack_m3, spec_.initial_volume_m3));
  // Strang splitting: half the flows, the volume change, the other half (second order).
  flow(s, t_since_fire_s, dt_s / 2);
  const double vent = s.vent_flow_kg_per_s, leak = s.leak_flow_kg_per_s;
  const double inflow = s.inflow_kg_per_s;
  const double u_before = s.internal_energy_J;  // isentropic: T V^(gamma-1) and P V^gamma kept
  s.internal_energy_J *= std::pow(s.volume_m3 / volume_m3, spec_.gas.gamma() - 1);
  s.work_J += u_before - s.internal_energy_J;
  s.volume_m3 = volume_m3;
  flow(s, t_since_fire_s + dt_s / 2, dt_s / 2);
  s.vent_flow_kg_per_s = 0.5 * (vent + s.vent_flow_kg_per_s);  // the step's mean flows
  s.leak_flow_kg_per_s = 0.5 * (leak + s.leak_flow_kg_per_s);
  s.inflow_kg_per_s = 0.5 * (inflow + s.inflow_kg_per_s);
}

}  // namespace occsim::restraints
