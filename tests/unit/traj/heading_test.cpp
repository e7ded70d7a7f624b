#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "rig/io/error.hpp"
#include "rig/traj/heading.hpp"

using namespace rig::traj;

TEST_CASE("heading_text says the policy as --heading does") {
  CHECK(heading_text(HeadingSpec{}) == "tangent");
  HeadingSpec f;
  f.mode = HeadingSpec::Mode::fixed;
  f.fixed_rad = -0.25;
  CHECK(heading_text(f) == "fixed:-0.25");
}

TEST_CASE("unwrap_near keeps an angle within pi of its neighbour") {
  CHECK(unwrap_near(-3.1, 3.1) == doctest::Approx(-3.1 + 2 * M_PI));
  CHECK(unwrap_near(0.5, 4 * M_PI) == doctest::Approx(0.5 + 4 * M_PI));
  CHECK(unwrap_near(1, 0) == 1);
}

TEST_CASE("limiter: a step of the target is reached within the limits, exactly") {
  const double w_max = 0.075, a_max = 0.015, dt = 0.1;
  HeadingLimiter lim(w_max, a_max);
  lim.reset(0, 0);
  const double target = M_PI / 6;
  double prev_w = 0, prev_theta = 0;
  int k = 0;
  for (; k < 10000 && !lim.settled(target, 0); ++k) {
    lim.step(target, 0, dt);
    CHECK(std::fabs(lim.omega()) <= w_max * (1 + 1e-12));
    CHECK(std::fabs(lim.omega() - prev_w) <= a_max * dt * (1 + 1e-12));
    CHECK(std::fabs(lim.theta() - prev_theta) <= w_max * dt * (1 + 1e-12));
    // never overshoots the target
    CHECK(lim.theta() <= target + 1e-12);
    prev_w = lim.omega();
    prev_theta = lim.theta();
  }
  CHECK(lim.settled(target, 0));
  // no slower than the time-optimal trapezoid (11.98 s) by more than a few periods
  CHECK(k * dt < 2 * 5 + (target - 0.375) / w_max + 1.0);
}

TEST_CASE("limiter: without active limits it follows the target exactly") {
  HeadingLimiter lim(10, 100);
  lim.reset(0, 0.1);
  for (int k = 1; k <= 100; ++k) {
    lim.step(0.1 * k * 0.01, 0.1, 0.01);
    CHECK(lim.theta() == doctest::Approx(0.1 * k * 0.01).epsilon(1e-12));
  }
}
