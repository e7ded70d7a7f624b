#include "rig/sim/nozzle.hpp"

#include <cmath>

namespace rig::sim {

NozzleFlow nozzle_flow(const NozzleGas& g, double p_t) {
  NozzleFlow f;
  if (!(p_t > g.ambient_Pa)) return f;
  const double gm1 = g.gamma - 1.0;
  // exit Mach: 1 when choked, else from p_0/p_t = (1 + (g-1)/2 M^2)^(-g/(g-1))
  const double critical = std::pow(2.0 / (g.gamma + 1.0), g.gamma / gm1);
  double mach = 1.0;
  double p_exit = p_t * critical;
  f.choked = g.ambient_Pa <= p_exit;
  if (!f.choked) {
    p_exit = g.ambient_Pa;
    mach = std::sqrt(2.0 / gm1 * (std::pow(p_t / g.ambient_Pa, gm1 / g.gamma) - 1.0));
  }
  const double stag = 1.0 + 0.5 * gm1 * mach * mach;
  const double t_exit = g.temperature_K / stag;
  const double v_exit = mach * std::sqrt(g.gamma * g.gas_constant * t_exit);
  const double rho_exit = p_exit / (g.gas_constant * t_exit);
  // A_e = A* for a convergent nozzle; mdot = rho_e V_e A_e (= Figure 4.6's choked formula at M = 1)
  f.mass_flow_kg_s = rho_exit * v_exit * g.throat_area_m2;
  f.thrust_N = f.mass_flow_kg_s * v_exit + (p_exit - g.ambient_Pa) * g.throat_area_m2;
  return f;
}

} // namespace rig::sim
