// Property test: over randomized shapes and limits, the sampled trajectory
// never exceeds the speed, acceleration, jerk or heading-rate limits, and ends exactly at the
// path's end. Seeded: RIG_TEST_SEED, count scaled by RIG_TEST_SCALE.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "rig/io/error.hpp"
#include "rig/traj/polyline.hpp"
#include "rig/traj/sampler.hpp"
#include "support/seed.hpp"

using namespace rig::traj;

namespace {

struct Case {
  PathPtr path;
  ProfileLimits limits;
  HeadingSpec heading;
  std::string what;
};

Case random_case(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  const auto between = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  // log-uniform positive numbers
  const auto scale = [&](double lo, double hi) { return std::exp(between(std::log(lo), std::log(hi))); };
  Case c;
  switch (std::uniform_int_distribution<int>(0, 4)(rng)) {
    case 0:
      c.path = make_line({between(-5, 5), between(-5, 5)}, {between(-5, 5), between(-5, 5)});
      c.what = "line";
      break;
    case 1:
      c.path = make_arc({between(-5, 5), between(-5, 5)}, scale(0.05, 5), between(-M_PI, M_PI), between(0.1, 6) * (u(rng) < 0.5 ? -1 : 1));
      c.what = "arc";
      break;
    case 2:
      c.path = make_arc_length_path(make_sine_curve(scale(0.01, 1) * (u(rng) < 0.2 ? -1 : 1), between(-1, 1), scale(0.01, 2), scale(1, 40)));
      c.what = "sine";
      break;
    case 3:
      c.path = make_arc_length_path(make_parabola_curve(scale(0.01, 1), between(-0.5, 0.5), scale(1, 30)));
      c.what = "parabola";
      break;
    default: {
      // a polyline of 3..6 points, blended with a radius its shortest leg allows
      std::vector<Waypoint> pts;
      Vec2 p(0, 0);
      double heading = between(-M_PI, M_PI), shortest = 1e9, worst_tan = 0;
      const int n = std::uniform_int_distribution<int>(3, 6)(rng);
      for (int i = 0; i < n; ++i) {
        pts.push_back({p, {}});
        const double leg = scale(0.1, 3);
        shortest = std::min(shortest, leg);
        const double turn = between(-2.5, 2.5);
        if (i > 0) worst_tan = std::max(worst_tan, std::tan(std::fabs(turn) / 2));
        heading += turn;
        p += leg * Vec2(std::cos(heading), std::sin(heading));
      }
      const double r = 0.45 * shortest / std::max(worst_tan, 1e-3) * u(rng);
      const auto legs = make_polyline(pts, r);
      c.path = legs.size() == 1 ? legs.front() : make_line({0, 0}, {1, 0});
      c.what = "polyline";
    }
  }
  const double L = c.path->length();
  c.limits.v_max = scale(0.01, 3);
  c.limits.a_max = scale(0.005, 3);
  if (u(rng) < 0.5) c.limits.j_max = scale(0.01, 20);
  // boundary speeds joinable within the path: v_end^2 <= v_start^2 + 2 a L (checked by the planner)
  if (u(rng) < 0.3) c.limits.v_start = c.limits.v_max * u(rng);
  if (u(rng) < 0.3) c.limits.v_end = std::min(c.limits.v_max, std::sqrt(c.limits.a_max * L)) * u(rng);
  if (u(rng) < 0.2) c.heading.mode = HeadingSpec::Mode::fixed, c.heading.fixed_rad = between(-3, 3);
  if (u(rng) < 0.5) {
    c.heading.omega_max = scale(0.2, 5);
    c.heading.alpha_max = scale(0.2, 20);
  }
  return c;
}

} // namespace

TEST_CASE("limits are never exceeded over randomized shapes (>= 10^4 seeded cases)") {
  const std::uint64_t seed = rig::test::seed();
  std::mt19937_64 rng(seed);
  const std::size_t n = rig::test::cases(10000);
  std::size_t checked = 0, rejected = 0;
  for (std::size_t i = 0; checked < n && i < 2 * n; ++i) {
    Case c = random_case(rng);
    Plan plan;
    plan.heading = c.heading;
    try {
      plan.moves.push_back({c.path, plan_profile(c.path->length(), c.limits)});
    } catch (const rig::Error& e) {
      // boundary speeds the planner proves impossible are refused, never sampled
      REQUIRE(e.code() == rig::Exit::usage);
      ++rejected;
      continue;
    }
    // about 150 samples over the motion
    plan.period_s = std::max(plan.moves.front().profile.duration_s() / 150, 1e-3);
    const ProfileLimits& l = c.limits;
    const HeadingSpec& h = c.heading;
    INFO("seed ", seed, " case ", i, " ", c.what, " L ", c.path->length(), " vmax ", l.v_max, " amax ", l.a_max, " jmax ", l.j_max,
         " v0 ", l.v_start, " v1 ", l.v_end, " omega_max ", h.omega_max, " alpha_max ", h.alpha_max);
    const auto samples = sample_all(plan);
    REQUIRE(samples.size() >= 2);
    const double tol = 1e-9;
    bool ok = true;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const Sample& s = samples[k];
      const double v = std::hypot(s.vx, s.vy);
      ok &= v <= l.v_max * (1 + tol);
      if (k == 0) continue;
      const Sample& p = samples[k - 1];
      const double dt = s.t - p.t;
      ok &= dt > 0;
      ok &= s.s >= p.s && s.s - p.s <= l.v_max * dt * (1 + tol);
      // |d|v|/dt| <= amax, checked between samples
      ok &= std::fabs(v - std::hypot(p.vx, p.vy)) <= l.a_max * dt * (1 + tol) + 1e-15;
      // jerk: the second difference of the speed over equal steps
      if (l.j_max > 0 && k + 1 < samples.size() && std::fabs(samples[k + 1].t - s.t - dt) < 1e-12 * dt) {
        const double v2 = std::hypot(samples[k + 1].vx, samples[k + 1].vy);
        ok &= std::fabs(v2 - 2 * v + std::hypot(p.vx, p.vy)) <= l.j_max * dt * dt * (1 + 1e-6) + 1e-15;
      }
      // heading rate and acceleration
      if (h.limited() && h.mode == HeadingSpec::Mode::tangent) {
        ok &= std::fabs(s.omega) <= h.omega_max * (1 + tol);
        // (the last sample may snap onto the settled target by under 1e-12)
        ok &= std::fabs(s.theta - p.theta) <= h.omega_max * dt * (1 + tol) + 2e-12 * std::max(1.0, std::fabs(s.theta));
        ok &= std::fabs(s.alpha) <= h.alpha_max * (1 + tol);
        ok &= std::fabs(s.omega - p.omega) <= h.alpha_max * dt * (1 + tol) + 1e-15;
      }
      if (h.mode == HeadingSpec::Mode::fixed) ok &= s.theta == h.fixed_rad && s.omega == 0;
      if (!ok) {
        INFO("sample ", k, " t ", s.t);
        CHECK(ok);
        break;
      }
    }
    // the end: at the path's end, at the end speed
    const Sample& end = samples.back();
    const PathPoint want = c.path->at(c.path->length());
    CHECK((Vec2(end.x, end.y) - want.p_world).norm() <= 1e-9 * std::max(1.0, want.p_world.norm()));
    CHECK(std::fabs(end.s - c.path->length()) <= 1e-12 * c.path->length());
    if (l.v_end == 0) CHECK(std::hypot(end.vx, end.vy) == 0);
    if (h.mode == HeadingSpec::Mode::tangent && l.v_end == 0)
      CHECK(std::fabs(unwrap_near(std::atan2(want.tangent.y(), want.tangent.x()), end.theta) - end.theta) <= 1e-9);
    ++checked;
  }
  MESSAGE("seed ", seed, ": ", checked, " cases checked, ", rejected, " refused as infeasible");
  CHECK(checked == n);
}
