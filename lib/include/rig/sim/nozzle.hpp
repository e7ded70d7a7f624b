#pragma once
// Thrust and mass flow of a convergent nozzle from its total pressure (thesis Figure 4.6, the
// NASA isentropic relations): choked (exit Mach 1) while p_t/p_0 exceeds the critical ratio.

namespace rig::sim {

struct NozzleGas {
  double throat_area_m2;
  double temperature_K;   //!< total temperature
  double gamma;
  double gas_constant;    //!< J/(kg K)
  double ambient_Pa;
};

struct NozzleFlow {
  double thrust_N = 0;
  double mass_flow_kg_s = 0;
  bool choked = false;
};

//! Flow of one nozzle at total pressure `p_total_Pa` (no flow at or below ambient).
NozzleFlow nozzle_flow(const NozzleGas& gas, double p_total_Pa);

} // namespace rig::sim
