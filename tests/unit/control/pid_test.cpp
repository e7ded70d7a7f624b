// rigfw::pid_step: tracking, derivative filter, no derivative kick, and both anti-windup modes.
#include <cmath>

#include <doctest/doctest.h>

#include "rigfw/pid.hpp"

namespace {
// a first-order plant dy/dt = (u - y) / tau, integrated exactly over dt
double plant(double y, double u, double tau, double dt) { return u + (y - u) * std::exp(-dt / tau); }
} // namespace

TEST_CASE("PI on a first-order plant removes the steady-state error") {
  rigfw::PidConfig<double> c;
  c.kp = 2;
  c.ki = 5;
  rigfw::PidState<double> s;
  double y = 0;
  for (int k = 0; k < 2000; ++k) y = plant(y, rigfw::pid_step(c, s, 1.0, y, 0.01), 0.5, 0.01);
  CHECK(y == doctest::Approx(1.0).epsilon(1e-6));
  CHECK(s.integral == doctest::Approx(1.0).epsilon(1e-4)); // u = y at rest, all of it integral
}

TEST_CASE("the derivative acts on the measurement (no kick on a setpoint step) and is filtered") {
  rigfw::PidConfig<double> c;
  c.kd = 1;
  c.derivative_filter_s = 0.1;
  rigfw::PidState<double> s;
  CHECK(rigfw::pid_step(c, s, 0.0, 0.0, 0.01) == 0.0);
  CHECK(rigfw::pid_step(c, s, 5.0, 0.0, 0.01) == 0.0); // setpoint step: no kick
  // a measurement ramp of slope 1: D -> -kd * 1 with time constant tf
  double y = 0, d = 0;
  for (int k = 1; k <= 100; ++k) d = rigfw::pid_step(c, s, 0.0, y += 0.01, 0.01) - 0.0;
  CHECK(d == doctest::Approx(-1.0).epsilon(1e-3));
  // the first step of the ramp is damped by the filter: kd dy / (tf + dt) = 0.01 / 0.11
  rigfw::pid_reset(s);
  (void)rigfw::pid_step(c, s, 0.0, 0.0, 0.01);
  CHECK(rigfw::pid_step(c, s, 0.0, 0.01, 0.01) == doctest::Approx(-0.01 / 0.11));
}

TEST_CASE("anti-windup: a saturated loop recovers much faster than a wound-up one") {
  // a setpoint the output cannot reach for 3 s, then a reachable one; the time to settle within
  // 2 % after the drop, against a plain PI whose integral winds up (the baseline, written here)
  const auto settle = [](auto&& controller) {
    double y = 0;
    int last_out = 0;
    for (int k = 0; k < 3000; ++k) {
      const double r = k < 300 ? 5.0 : 0.5;
      y = plant(y, controller(r, y), 0.2, 0.01);
      if (k >= 300 && std::abs(y - 0.5) > 0.01) last_out = k;
    }
    return (last_out - 300) * 0.01;
  };
  rigfw::PidConfig<double> c;
  c.kp = 1;
  c.ki = 4;
  c.output_min = -1;
  c.output_max = 1;
  double wound = 0;
  const double t_wound = settle([&](double r, double y) {
    wound += c.ki * (r - y) * 0.01;
    return std::fmax(-1.0, std::fmin(1.0, c.kp * (r - y) + wound));
  });
  rigfw::PidState<double> s1;
  const double t_cond = settle([&](double r, double y) { return rigfw::pid_step(c, s1, r, y, 0.01); });
  c.kaw = 10;
  rigfw::PidState<double> s2;
  const double t_back = settle([&](double r, double y) { return rigfw::pid_step(c, s2, r, y, 0.01); });
  CHECK(t_wound > 3.0);
  CHECK(t_cond < 0.5 * t_wound);
  CHECK(t_back < 0.5 * t_wound);
  MESSAGE("settling after the drop: wound-up ", t_wound, " s, conditional ", t_cond, " s, back-calculation ", t_back, " s");
}

TEST_CASE("conditional integration stops the integral at the limit but lets it unwind") {
  rigfw::PidConfig<double> c;
  c.ki = 1;
  c.output_max = 1;
  c.output_min = -1;
  rigfw::PidState<double> s;
  for (int k = 0; k < 500; ++k) (void)rigfw::pid_step(c, s, 10.0, 0.0, 0.01);
  CHECK(s.integral <= 1.0 + 0.1);
  CHECK(s.saturated);
  const double before = s.integral;
  (void)rigfw::pid_step(c, s, -10.0, 0.0, 0.01); // error reverses: integrate back down
  CHECK(s.integral < before);
}

TEST_CASE("the PID compiles and runs in float") {
  rigfw::PidConfig<float> c;
  c.kp = 1.5f;
  rigfw::PidState<float> s;
  CHECK(rigfw::pid_step(c, s, 1.0f, 0.0f, 0.01f) == doctest::Approx(1.5f));
}
