#include <doctest/doctest.h>

#include <cmath>

#include "rig/io/error.hpp"
#include "rig/traj/profile.hpp"

using namespace rig::traj;

TEST_CASE("trapezoid: the thesis's Trajectory_form numbers (vmax 0.06, amax 0.002)") {
  const double L = 2.677993;
  const Profile p = plan_trapezoid(L, {.v_max = 0.06, .a_max = 0.002});
  // ramps of 30 s covering 0.9 m each, cruise for the rest
  CHECK(p.duration_s() == doctest::Approx(60 + (L - 1.8) / 0.06).epsilon(1e-14));
  for (double t = 0; t <= p.duration_s() + 1; t += 0.25) {
    const ProfileState st = p.at(t);
    const double T = p.duration_s();
    double s = 0, v = 0, a = 0;
    if (t < 30) s = 0.001 * t * t, v = 0.002 * t, a = 0.002;
    else if (t < T - 30) s = 0.9 + 0.06 * (t - 30), v = 0.06, a = 0;
    else if (t < T) s = L - 0.001 * (T - t) * (T - t), v = 0.002 * (T - t), a = -0.002;
    else s = L, v = 0, a = 0;
    CHECK(std::fabs(st.s - s) < 1e-12);
    CHECK(std::fabs(st.v - v) < 1e-14);
    // (the acceleration jumps at the switching times)
    INFO("t ", t);
    if (std::fabs(t - 30) > 1e-9 && std::fabs(t - (T - 30)) > 1e-9 && std::fabs(t - T) > 1e-9) CHECK(std::fabs(st.a - a) < 1e-15);
  }
  CHECK(p.at(p.duration_s()).s == L);
}

TEST_CASE("triangle when the distance is too short to reach vmax") {
  // 2*0.5*a*t_ramp^2 = 0.9 > 0.5: peak sqrt(a L) = 0.0316..., time 2 sqrt(L/a)
  const Profile p = plan_trapezoid(0.5, {.v_max = 0.06, .a_max = 0.002});
  CHECK(p.duration_s() == doctest::Approx(2 * std::sqrt(0.5 / 0.002)).epsilon(1e-14));
  const ProfileState mid = p.at(p.duration_s() / 2);
  CHECK(mid.v == doctest::Approx(std::sqrt(0.002 * 0.5)).epsilon(1e-14));
  CHECK(mid.s == doctest::Approx(0.25).epsilon(1e-14));
  CHECK(p.pieces().size() == 2);
}

TEST_CASE("start and end speeds") {
  // from 0.5 to 0.2 over 3 m at vmax 1, amax 0.5: vp = sqrt(aL + (v0^2+v1^2)/2) = sqrt(1.645)
  const Profile p = plan_trapezoid(3, {.v_max = 1, .a_max = 0.5, .v_start = 0.5, .v_end = 0.2});
  const double vp = std::sqrt(0.5 * 3 + 0.5 * (0.25 + 0.04));
  CHECK(vp > 1);
  CHECK(p.at(0).v == 0.5);
  CHECK(p.at(p.duration_s()).v == 0.2);
  CHECK(p.at(p.duration_s()).s == 3);
  // vmax is reached: accel (1-0.5)/0.5 = 1 s, decel 1.6 s, cruise (3 - 0.75 - 0.96)/1
  CHECK(p.duration_s() == doctest::Approx(1 + 1.6 + (3 - 0.75 - 0.96)).epsilon(1e-14));
  // speeds that cannot be joined
  CHECK_THROWS_AS((void)plan_trapezoid(0.1, {.v_max = 1, .a_max = 0.5, .v_start = 0, .v_end = 1}), rig::Error);
}

TEST_CASE("limits are checked with usage errors naming the flag") {
  const auto message = [](const ProfileLimits& l) {
    try {
      (void)plan_profile(1, l);
    } catch (const rig::Error& e) {
      CHECK(e.code() == rig::Exit::usage);
      return e.message();
    }
    return std::string();
  };
  CHECK(message({.v_max = 0, .a_max = 1}).find("--vmax") != std::string::npos);
  CHECK(message({.v_max = -1, .a_max = 1}).find("--vmax") != std::string::npos);
  CHECK(message({.v_max = std::nan(""), .a_max = 1}).find("--vmax") != std::string::npos);
  CHECK(message({.v_max = 1, .a_max = 0}).find("--amax") != std::string::npos);
  CHECK(message({.v_max = 1, .a_max = 1, .j_max = -1}).find("--jmax") != std::string::npos);
  CHECK(message({.v_max = 1, .a_max = 1, .v_start = 2}).find("--v-start") != std::string::npos);
  CHECK(message({.v_max = 1, .a_max = 1, .v_end = -1}).find("--v-end") != std::string::npos);
}
