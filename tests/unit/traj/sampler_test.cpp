#include <doctest/doctest.h>

#include <cmath>

#include "fixture.hpp"
#include "rig/io/error.hpp"
#include "rig/traj/sampler.hpp"

using namespace rig::traj;

namespace {
Plan line_plan(double length, ProfileLimits l, double dt, double duration = 0) {
  Plan p;
  p.moves.push_back({make_line({0, 0}, {length, 0}), plan_profile(length, l)});
  p.period_s = dt;
  p.duration_s = duration;
  return p;
}
} // namespace

TEST_CASE("samples at k*dt, the last at or after the motion's end, padded to --duration") {
  const Plan p = line_plan(1, {.v_max = 0.5, .a_max = 0.25}, 0.3);
  const auto s = sample_all(p);
  const double T = Sampler(p).motion_time_s(); // 1/0.5 + 0.5/0.25 = 4 s
  CHECK(T == doctest::Approx(4));
  REQUIRE(s.size() == 15); // 0, 0.3, ..., 4.2
  CHECK(s.back().t == doctest::Approx(4.2));
  CHECK(s.back().x == 1);
  const auto padded = sample_all(line_plan(1, {.v_max = 0.5, .a_max = 0.25}, 0.1, 10));
  REQUIRE(padded.size() == 101);
  CHECK(padded[57].t == 5.7); // k/10: the shortest decimal
  CHECK(padded.back().t == 10);
  CHECK(padded.back().x == 1);
  CHECK(padded.back().vx == 0);
}

TEST_CASE("a duration shorter than the motion, or a bad period, is a usage error") {
  CHECK_THROWS_AS(Sampler(line_plan(1, {.v_max = 0.5, .a_max = 0.25}, 0.1, 3)), rig::Error);
  CHECK_THROWS_AS(Sampler(line_plan(1, {.v_max = 0.5, .a_max = 0.25}, 0)), rig::Error);
  CHECK_THROWS_AS(Sampler(line_plan(1, {.v_max = 0.5, .a_max = 0.25}, -0.1)), rig::Error);
  CHECK_THROWS_AS(Sampler(line_plan(1, {.v_max = 0.5, .a_max = 0.25}, std::nan(""))), rig::Error);
}

TEST_CASE("a motion ending at --v-end > 0 ends with its last sample at its end, still moving") {
  const Plan p = line_plan(1, {.v_max = 0.5, .a_max = 0.25, .v_end = 0.3}, 0.3);
  const auto s = sample_all(p);
  const double T = Sampler(p).motion_time_s();
  CHECK(s.back().t == T);
  CHECK(s.back().x == 1);
  CHECK(s.back().vx == doctest::Approx(0.3));
  CHECK(s[s.size() - 2].t < T);
  CHECK_THROWS_AS(Sampler(line_plan(1, {.v_max = 0.5, .a_max = 0.25, .v_end = 0.3}, 0.1, 20)), rig::Error);
}

TEST_CASE("a limited tangent heading lags, then settles exactly on the end tangent") {
  Plan p;
  // a quarter circle of radius 0.5 at 0.5 m/s wants omega 1 rad/s; the limit is 0.2
  p.moves.push_back({make_arc({0, 0.5}, 0.5, -M_PI / 2, M_PI / 2), plan_profile(M_PI / 4, {.v_max = 0.5, .a_max = 1})});
  p.heading.omega_max = 0.2;
  p.heading.alpha_max = 0.5;
  p.period_s = 0.05;
  const auto s = sample_all(p);
  const double T = Sampler(p).motion_time_s();
  CHECK(s.back().t > T + 5); // the turn of pi/2 at 0.2 rad/s takes over 7.8 s
  CHECK(s.back().theta == doctest::Approx(M_PI / 2).epsilon(1e-12));
  CHECK(s.back().omega == 0);
  for (std::size_t k = 1; k < s.size(); ++k) {
    CHECK(std::fabs(s[k].omega) <= 0.2 * (1 + 1e-12));
    CHECK(std::fabs(s[k].omega - s[k - 1].omega) <= 0.5 * 0.05 * (1 + 1e-12));
  }
}

TEST_CASE("fixed heading and hold") {
  Plan p = line_plan(1, {.v_max = 0.5, .a_max = 0.25}, 0.1);
  p.heading.mode = HeadingSpec::Mode::fixed;
  p.heading.fixed_rad = 1.25;
  for (const Sample& s : sample_all(p)) CHECK((s.theta == 1.25 && s.omega == 0 && s.alpha == 0));
  Plan hold;
  hold.start_position = {2, 3};
  hold.start_theta_rad = -1;
  hold.period_s = 0.5;
  hold.duration_s = 2;
  const auto h = sample_all(hold);
  REQUIRE(h.size() == 5);
  for (const Sample& s : h) CHECK((s.x == 2 && s.y == 3 && s.theta == -1 && s.vx == 0));
}

TEST_CASE("--filter-hz smooths velocities at the real sample rate and keeps their mean") {
  auto s = sample_all(line_plan(2, {.v_max = 0.5, .a_max = 0.5}, 0.01, 8));
  const auto raw = s;
  filter_velocities(s, 1, 0.01);
  double area_raw = 0, area = 0, worst_jump_raw = 0, worst_jump = 0;
  for (std::size_t k = 1; k < s.size(); ++k) {
    area_raw += raw[k].vx * 0.01;
    area += s[k].vx * 0.01;
    worst_jump_raw = std::max(worst_jump_raw, std::fabs(raw[k].ax - raw[k - 1].ax));
    worst_jump = std::max(worst_jump, std::fabs(s[k].ax - s[k - 1].ax));
    // accelerations are the derivatives of the filtered velocities
    if (k + 1 < s.size()) CHECK(s[k].ax == doctest::Approx((s[k + 1].vx - s[k - 1].vx) / 0.02));
  }
  CHECK(area == doctest::Approx(area_raw).epsilon(1e-3));
  CHECK(worst_jump < worst_jump_raw / 10);
  // positions are not filtered
  CHECK(s.back().x == 2);
}

TEST_CASE("--filter-hz 1 on a line sampled at 10 Hz equals Octave's filtfilt and gradient to 1e-12") {
  auto s = sample_all(line_plan(1, {.v_max = 0.5, .a_max = 0.5}, 0.1, 4));
  const auto t = rig::test::fixture("filter_line.csv");
  REQUIRE(s.size() == t.rows());
  for (std::size_t k = 0; k < s.size(); ++k) CHECK(s[k].vx == doctest::Approx(rig::test::column_value(t, "v", k)).epsilon(1e-15));
  filter_velocities(s, 1, 0.1);
  for (std::size_t k = 0; k < s.size(); ++k) {
    CHECK(std::fabs(s[k].vx - rig::test::column_value(t, "v_filtered", k)) < 1e-12);
    CHECK(std::fabs(s[k].ax - rig::test::column_value(t, "a_filtered", k)) < 1e-12);
    CHECK(s[k].vy == 0);
  }
}
