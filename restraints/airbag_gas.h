// The gas of a uniform-pressure control-volume airbag (LS-DYNA's simple airbag model, Radioss's
// monitored volume; docs/airbags.md): one ideal gas at pressure P, temperature T and volume V,
//   P V = m R T,  R = cp - cv,  gamma = cp / cv,  U = m cv T,
//   dm/dt = m_in - m_vent - m_leak,
//   dU/dt = m_in cp T_in - (m_vent + m_leak) cp T - P dV/dt   (adiabatic walls).
// The inflator gives m_in and T_in against time since firing (a tank-test table). Vents and fabric
// leakage flow out by the isentropic orifice law
//   m_out = Cd A rho Q^(1/gamma) sqrt(2 cp T (1 - Q^((gamma-1)/gamma))),  rho = P / (R T),
//   Q = P_ambient / P, held at no less than the critical ratio (2/(gamma+1))^(gamma/(gamma-1))
//   (0.528 for gamma = 1.4: the flow is choked), and no flow while P <= P_ambient;
// the fabric's leak area is its porosity times its area (Cd 1). Each step is split (Strang): the
// flows over half the step, the volume change as an isentropic compression or expansion of the gas
// held (P V^gamma kept exactly), the flows over the other half (explicit, the inflator at each
// half's middle; a half step removes at most half the gas). Fabric holds no suction: the gas
// fills the room the bag offers only down to ambient pressure, V <= V_s (P / P_ambient)^(1/gamma)
// from the state V_s at P before the step (its isentropic volume at ambient; never below the
// folded bag's); the rest of the bag hangs slack.
#pragma once

#include <vector>

namespace occsim::restraints {

struct GasProperties {
  double cp_J_per_kg_K = 1040;  // nitrogen, the main product of airbag inflators
  double cv_J_per_kg_K = 743;
  // Returns the gas constant R = cp - cv (J/(kg K)).
  double r_J_per_kg_K() const { return cp_J_per_kg_K - cv_J_per_kg_K; }
  // Returns gamma = cp / cv.
  double gamma() const { return cp_J_per_kg_K / cv_J_per_kg_K; }
};

struct AirbagGasSpec {
  GasProperties gas;
  // Inflator: mass flow (kg/s) and gas temperature (K) against time since firing (s); no flow
  // outside the table.
  std::vector<double> inflator_time_s{0, 0.005, 0.025, 0.04};
  std::vector<double> inflator_mass_flow_kg_per_s{0, 5.0, 2.5, 0};
  std::vector<double> inflator_temperature_K{800, 800, 800, 800};
  double vent_area_m2 = 0.0028;  // two 42 mm vents
  double vent_discharge_coefficient = 0.7;
  double leak_area_m2 = 0;  // fabric porosity times fabric area
  double ambient_pressure_Pa = 101325;
  double ambient_temperature_K = 293.15;
  double initial_volume_m3 = 0.001;  // the folded bag, filled with gas at ambient P and T
};

// Returns the mass flow (kg/s) of gas at pressure P (Pa) and temperature T (K) out through an
// orifice of area A (m^2) and discharge coefficient Cd into ambient pressure Pa (Pa): the
// isentropic orifice law, choked below the critical pressure ratio; 0 when P <= Pa.
double orifice_mass_flow_kg_per_s(const GasProperties& gas, double Cd, double area_m2,
                                  double pressure_Pa, double temperature_K,
                                  double ambient_pressure_Pa);

// The gas state and what has flowed so far (for the energy balance).
struct AirbagGasState {
  double mass_kg = 0;
  double internal_energy_J = 0;
  double volume_m3 = 0;
  double vent_flow_kg_per_s = 0;  // in the last step
  double leak_flow_kg_per_s = 0;
  double inflow_kg_per_s = 0;
  double inflow_enthalpy_J = 0;  // integrals since the start
  double outflow_enthalpy_J = 0;
  double work_J = 0;  // done by the gas on its walls, integral of P dV
};

class AirbagGas {
 public:
  explicit AirbagGas(AirbagGasSpec spec);
  // Returns the state before firing: the folded bag's volume of ambient gas.
  AirbagGasState initial_state() const;
  // Advances s over dt (s) at time since firing t (s, the step's start), the gas taking of the
  // room the bag offers (m^3) what it fills without suction.
  void step(AirbagGasState& s, double t_since_fire_s, double dt_s, double room_m3) const;
  // Returns the temperature (K) of state s.
  double temperature_K(const AirbagGasState& s) const;
  // Returns the absolute pressure (Pa) of state s.
  double pressure_Pa(const AirbagGasState& s) const;
  const AirbagGasSpec& spec() const { return spec_; }

 private:
  // Advances s over dt (s) at its volume by the inflow, vent and leak flows.
  void flow(AirbagGasState& s, double t_since_fire_s, double dt_s) const;

  AirbagGasSpec spec_;
};

}  // namespace occsim::restraints
