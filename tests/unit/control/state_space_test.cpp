// rigfw::state_space_step: a discrete LQI of the non-rigid joint, designed by lib, run by the
// board's code on the ZOH plant, tracks a step; limits and hold-when-limited.
#include <cmath>

#include <doctest/doctest.h>

#include "rig/control/design.hpp"
#include "rig/control/zoh.hpp"
#include "rig/io/data.hpp"
#include "rigfw/state_space.hpp"

TEST_CASE("the joint's LQI as a state-space controller tracks a 0.3 rad step on the ZOH plant") {
  using namespace rig::control;
  const Design d = read_design(rig::io::load_json(rig::io::find_data("joint1-lqi", rig::io::DataKind::design).string()));
  const Gains g = design_gains(d);
  const double dt = *d.dt_s;
  const auto zoh = c2d_zoh(d.plant.model.A, d.plant.model.B, dt);
  // controller state z (integral of r - theta_j): z+ = z + dt (r - theta_j);
  // u = -K_state (x - x_ref) - K_i z with x_ref = (r, 0, r): inputs v = (r, theta_j, omega_j, theta_m)
  rigfw::StateSpaceConfig<double, 1, 4, 1> c;
  c.A[0][0] = 1;
  c.B[0][0] = dt;
  c.B[0][1] = -dt;
  c.C[0][0] = -g.K_integral(0, 0);
  c.D[0][0] = g.K_state(0, 0) + g.K_state(0, 2);
  c.D[0][1] = -g.K_state(0, 0);
  c.D[0][2] = -g.K_state(0, 1);
  c.D[0][3] = -g.K_state(0, 2);
  c.limited = true;
  c.u_min[0] = -12;
  c.u_max[0] = 12;
  rigfw::StateSpaceState<double, 1> s;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  const double r = 0.3;
  double u[1];
  int settled_at = -1;
  for (int k = 0; k < 2000; ++k) {
    const double v[4] = {r, x(0), x(1), x(2)};
    rigfw::state_space_step(c, s, v, u);
    CHECK(std::abs(u[0]) <= 12.0);
    x = zoh.Ad * x + zoh.Bd * u[0];
    if (std::abs(x(0) - r) > 0.02 * r) settled_at = -1;
    else if (settled_at < 0) settled_at = k;
  }
  CHECK(x(0) == doctest::Approx(r).epsilon(1e-6));
  CHECK(settled_at >= 0);
  CHECK(settled_at * dt < 1.0);
}

TEST_CASE("a static gain (no states) with output limits, and hold-when-limited") {
  rigfw::StateSpaceConfig<float, 0, 2, 1> k;
  k.D[0][0] = 2.0f;
  k.D[0][1] = -1.0f;
  rigfw::StateSpaceState<float, 0> ks;
  float u[1];
  const float v[2] = {1.0f, 0.5f};
  rigfw::state_space_step(k, ks, v, u);
  CHECK(u[0] == doctest::Approx(1.5f));

  rigfw::StateSpaceConfig<double, 1, 1, 1> c; // an integrator u = x, x+ = x + v
  c.A[0][0] = 1;
  c.B[0][0] = 1;
  c.C[0][0] = 1;
  c.limited = true;
  c.u_min[0] = -1;
  c.u_max[0] = 1;
  c.hold_when_limited = true;
  rigfw::StateSpaceState<double, 1> s;
  double y[1];
  const double one[1] = {1.0};
  for (int i = 0; i < 10; ++i) rigfw::state_space_step(c, s, one, y);
  CHECK(y[0] == 1.0);
  CHECK(s.limited);
  CHECK(s.x[0] == doctest::Approx(2.0)); // held once the output hit the limit
}
