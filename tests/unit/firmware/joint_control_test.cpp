// joint::controller: the state-space form of the joint's discrete LQI gives the law it stands
// for, u = -K_state (x - x_ref) - K_integral z with z+ = z + T (theta_ref - theta_j), on random
// inputs; and it limits at the supply, holding z while it does.
#include <algorithm>
#include <random>

#include <doctest/doctest.h>

#include "joint/joint_control.hpp"
#include "support/seed.hpp"

TEST_CASE("the state-space form is the LQI law, step by step") {
  const auto seed = rig::test::seed();
  CAPTURE(seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> gain(-500, 500), angle(-0.5, 0.5), rate(-3, 3);
  for (std::size_t trial = 0; trial < rig::test::cases(20); ++trial) {
    joint::Gains<double> g;
    for (double& k : g.K_state) k = gain(rng);
    g.K_integral = gain(rng);
    const double T = 0.005;
    const auto c = joint::controller(g, T, 1e9); // limit out of reach
    rigfw::StateSpaceState<double, 1> s;
    double z = 0;
    for (int k = 0; k < 50; ++k) {
      const double r = angle(rng), wr = rate(rng), th = angle(rng), w = rate(rng), thm = angle(rng);
      const double want = -(g.K_state[0] * (th - r) + g.K_state[1] * (w - wr) + g.K_state[2] * (thm - r)) - g.K_integral * z;
      const double v[joint::input_count] = {r, wr, th, w, thm};
      double u[1];
      rigfw::state_space_step(c, s, v, u);
      REQUIRE(u[0] == doctest::Approx(want).epsilon(1e-12).scale(1));
      z += T * (r - th);
      REQUIRE(s.x[0] == doctest::Approx(z).epsilon(1e-12).scale(1e-9));
    }
  }
}

TEST_CASE("the voltage is limited to the supply and the integral held while it is") {
  joint::Gains<double> g;
  g.K_state[0] = 100;
  g.K_integral = -1000;
  const auto c = joint::controller(g, 0.005, 12.0);
  rigfw::StateSpaceState<double, 1> s;
  const double v[joint::input_count] = {1.0, 0.0, 0.0, 0.0, 0.0}; // 1 rad short: 100 V wanted
  double u[1];
  rigfw::state_space_step(c, s, v, u);
  CHECK(u[0] == 12.0);
  CHECK(s.limited);
  CHECK(s.x[0] == 0.0);
  const double back[joint::input_count] = {-1.0, 0.0, 0.0, 0.0, 0.0};
  rigfw::state_space_step(c, s, back, u);
  CHECK(u[0] == -12.0);
  const double small[joint::input_count] = {0.01, 0.0, 0.0, 0.0, 0.0};
  rigfw::state_space_step(c, s, small, u);
  CHECK(u[0] == doctest::Approx(1.0));
  CHECK_FALSE(s.limited);
  CHECK(s.x[0] == doctest::Approx(0.005 * 0.01));
}
