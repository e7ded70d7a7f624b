// The wheel speed command: integrated torque, acceleration ramp, 50 % duty cap, cut-off (5.1.3, 7.2).
#include <doctest/doctest.h>

#include <cmath>

#include "airsat/motor_command.hpp"

TEST_CASE("integrated torque, ramp limited, opposite to the body torque") {
  rigfw::MotorConfig<double> c;
  c.wheel_inertia_kgm2 = 1e-3;
  c.accel_max_rad_s2 = 10;
  c.speed_full_scale_rad_s = 300;
  rigfw::MotorState<double> s;
  // +5 mN m on the body wants the wheel at -5 rad/s^2: under the ramp limit, followed exactly
  auto o = rigfw::motor_step(c, s, 5e-3, 0.0, 0.01);
  CHECK(s.speed_target_rad_s == doctest::Approx(-0.05));
  CHECK(s.speed_cmd_rad_s == doctest::Approx(-0.05));
  CHECK(o.enable);
  CHECK(o.reverse);
  CHECK(o.duty == doctest::Approx(0.05 / 300));
  // 50 mN m wants 50 rad/s^2: the command moves 0.1 rad/s per 10 ms tick; the theoretical speed
  // is one period's integration ahead of the speed sent (5.1.3), not the whole integral
  rigfw::MotorState<double> r;
  for (int k = 0; k < 10; ++k) rigfw::motor_step(c, r, -0.05, 0.0, 0.01);
  CHECK(r.speed_target_rad_s == doctest::Approx(0.9 + 0.5));
  CHECK(r.speed_cmd_rad_s == doctest::Approx(1.0));
  // the other reading keeps the whole integral apart
  c.integrate_ramped = false;
  rigfw::MotorState<double> w;
  for (int k = 0; k < 10; ++k) rigfw::motor_step(c, w, -0.05, 0.0, 0.01);
  CHECK(w.speed_target_rad_s == doctest::Approx(5.0));
  CHECK(w.speed_cmd_rad_s == doctest::Approx(1.0));
}

TEST_CASE("after the ramp has limited, a reversed torque reverses the command at once (no wind-up)") {
  rigfw::MotorConfig<double> c;
  c.wheel_inertia_kgm2 = 1e-3;
  c.accel_max_rad_s2 = 10;
  c.speed_full_scale_rad_s = 300;
  // 2 s of a torque the ramp cannot follow, then the opposite torque for one tick
  const auto ticks_still_rising = [&](bool ramped) {
    c.integrate_ramped = ramped;
    rigfw::MotorState<double> s;
    for (int k = 0; k < 200; ++k) rigfw::motor_step(c, s, -0.05, 0.0, 0.01);
    CHECK(s.speed_cmd_rad_s == doctest::Approx(20.0));
    int rising = 0;
    for (int k = 0; k < 1000; ++k) {
      const double before = s.speed_cmd_rad_s;
      rigfw::motor_step(c, s, 0.05, 0.0, 0.01);
      if (s.speed_cmd_rad_s <= before) break;
      ++rising;
    }
    return rising;
  };
  CHECK(ticks_still_rising(true) == 0);
  // the separate integral ran to 100 rad/s: the command keeps rising until it comes back to 20
  CHECK(ticks_still_rising(false) > 100);
}

TEST_CASE("the duty is capped at 50 %") {
  rigfw::MotorConfig<double> c;
  c.speed_full_scale_rad_s = 300;
  c.accel_max_rad_s2 = 1e9;
  rigfw::MotorState<double> s;
  rigfw::MotorOutput<double> o;
  for (int k = 0; k < 100; ++k) o = rigfw::motor_step(c, s, -1.0, 0.0, 0.01);
  CHECK(o.duty == doctest::Approx(0.5));
  CHECK(s.speed_cmd_rad_s == doctest::Approx(150.0));
  CHECK(s.speed_target_rad_s == doctest::Approx(150.0)); // no wind-up past the cap
}

TEST_CASE("chapter 7 cut-off: disabled only while torque and omega error are both small") {
  rigfw::MotorConfig<double> c;
  c.cutoff = true;
  rigfw::MotorState<double> s;
  s.speed_cmd_rad_s = s.speed_target_rad_s = 7.0;
  auto o = rigfw::motor_step(c, s, 0.005, 0.01, 0.01);
  CHECK_FALSE(o.enable);
  CHECK(s.speed_cmd_rad_s == 7.0); // kept for the restart
  o = rigfw::motor_step(c, s, 0.02, 0.01, 0.01);
  CHECK(o.enable);
  o = rigfw::motor_step(c, s, 0.005, -0.03, 0.01);
  CHECK(o.enable);
  c.cutoff = false;
  o = rigfw::motor_step(c, s, 0.0, 0.0, 0.01);
  CHECK(o.enable);
}
