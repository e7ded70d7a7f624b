// The spring-joint boards' gains from the designs the wheel-leg model names.
#include "wheel_leg_joint_gains.hpp"

#include <cmath>

#include <fmt/format.h>

#include "rig/control/design.hpp"
#include "rig/io/data.hpp"
#include "rig/io/error.hpp"

namespace rig::sim {

joint::Gains<double> wheel_leg_joint_gains(const WheelLegModel& m, int joint) {
  const io::Document doc = io::load_data(m.boards.joint_designs[static_cast<std::size_t>(joint)], io::DataKind::design);
  const control::Gains g = control::design_gains(control::read_design(doc));
  if (!g.dt_s || std::abs(*g.dt_s - m.boards.joint_period_s) > 1e-9)
    fail_data(fmt::format("{}: the joint design is not discrete at the joint boards' period {} s", doc.name, m.boards.joint_period_s));
  if (g.K_state.rows() != 1 || g.K_state.cols() != 3 || g.K_integral.size() != 1)
    fail_data(fmt::format("{}: expected a design of one input on (theta_j, omega_j, theta_m) with one integrator", doc.name));
  joint::Gains<double> out;
  for (int i = 0; i < 3; ++i) out.K_state[i] = g.K_state(0, i);
  out.K_integral = g.K_integral(0, 0);
  return out;
}

} // namespace rig::sim
