#include <doctest/doctest.h>

#include <cmath>

#include "rig/io/error.hpp"
#include "rig/traj/profile.hpp"

using namespace rig::traj;

TEST_CASE("s-curve reaching vmax and amax: T = L/vmax + vmax/amax + amax/jmax") {
  const Profile p = plan_s_curve(2, {.v_max = 0.5, .a_max = 0.2, .j_max = 1});
  CHECK(p.duration_s() == doctest::Approx(2 / 0.5 + 0.5 / 0.2 + 0.2 / 1).epsilon(1e-14));
  // jerk phases of amax/jmax = 0.2 s: a = j t, v = j t^2/2, s = j t^3/6
  CHECK(p.at(0.1).a == doctest::Approx(0.1).epsilon(1e-14));
  CHECK(p.at(0.1).v == doctest::Approx(0.005).epsilon(1e-14));
  CHECK(p.at(0.1).s == doctest::Approx(1.0 / 6000).epsilon(1e-13));
  CHECK(p.at(p.duration_s()).s == 2);
  CHECK(p.at(p.duration_s()).v == 0);
}

TEST_CASE("s-curve: jerk, acceleration and speed stay within limits, s and v continuous") {
  for (const double L : {0.01, 0.3, 2.0, 50.0}) {
    for (const double j : {0.05, 1.0, 40.0}) {
      const ProfileLimits l{.v_max = 0.5, .a_max = 0.2, .j_max = j, .v_start = 0.1, .v_end = 0.0};
      if (std::fabs(l.v_start * l.v_start) > 2 * l.a_max * L) continue;
      Profile p;
      try {
        p = plan_s_curve(L, l);
      } catch (const rig::Error&) {
        // boundary speeds that cannot be joined within a very short distance
        CHECK(L < 0.1);
        continue;
      }
      const double dt = p.duration_s() / 2000;
      ProfileState prev = p.at(0);
      CHECK(prev.v == doctest::Approx(0.1));
      for (int k = 1; k <= 2000; ++k) {
        const ProfileState st = p.at(k * dt);
        CHECK(st.v <= 0.5 * (1 + 1e-12));
        CHECK(std::fabs(st.a) <= 0.2 * (1 + 1e-12));
        CHECK(std::fabs(st.a - prev.a) <= j * dt * (1 + 1e-9) + 1e-15);
        CHECK(std::fabs(st.v - prev.v) <= 0.2 * dt * (1 + 1e-9) + 1e-15);
        CHECK(st.s >= prev.s);
        prev = st;
      }
      CHECK(p.at(p.duration_s()).s == L);
      CHECK(std::fabs(prev.s - L) < 1e-12 * std::max(1.0, L));
    }
  }
}

TEST_CASE("s-curve too short for amax: a triangular acceleration peaking below amax") {
  // dv*j < a^2: Tj = sqrt(dv/j), peak j*Tj
  const Profile p = plan_s_curve(100, {.v_max = 0.01, .a_max = 1, .j_max = 1});
  CHECK(p.at(0.1).a == doctest::Approx(0.1).epsilon(1e-14));
  CHECK(p.at(std::sqrt(0.01)).a == doctest::Approx(0.1).epsilon(1e-12));
  CHECK(p.duration_s() == doctest::Approx(100 / 0.01 + 2 * std::sqrt(0.01)).epsilon(1e-12));
}
