// Dead reckoning along exact arcs.
#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

#include "rig/kin/odometry.hpp"

using namespace rig::kin;
constexpr double pi = std::numbers::pi;

TEST_CASE("a straight line, then a half circle in one step") {
  Pose p;
  integrate_twist(p, {0.5, 0, 0}, 2.0);
  CHECK(p.x_m == doctest::Approx(1.0));
  CHECK(p.y_m == doctest::Approx(0).epsilon(1e-15));
  // v = 1 m/s, omega = 1 rad/s for pi s: a half circle of radius 1 to the left
  Pose q;
  integrate_twist(q, {1, 0, 1}, pi);
  CHECK(q.x_m == doctest::Approx(0).epsilon(1e-12));
  CHECK(q.y_m == doctest::Approx(2));
  CHECK(q.theta_rad == doctest::Approx(pi));
}

TEST_CASE("many small steps of a circle close it, sideways too") {
  Pose p;
  const int n = 1000;
  for (int i = 0; i < n; ++i) integrate_twist(p, {0, 0.3, 0.6}, 2 * pi / 0.6 / n);
  CHECK(p.x_m == doctest::Approx(0).epsilon(1e-9));
  CHECK(p.y_m == doctest::Approx(0).epsilon(1e-9));
  CHECK(p.theta_rad == doctest::Approx(2 * pi));
  // the small-angle series and the closed form agree where they meet
  Pose a, b;
  integrate_twist(a, {1, 0.5, 0.999e-4}, 1.0);
  integrate_twist(b, {1, 0.5, 1.001e-4}, 1.0);
  CHECK(a.x_m == doctest::Approx(b.x_m).epsilon(1e-7));
  CHECK(a.y_m == doctest::Approx(b.y_m).epsilon(1e-6));
}

TEST_CASE("the twist of a centre moved to the body origin") {
  const Twist o = twist_at_origin({0, 0, 2}, {0.5, 0});
  // spinning about (0.5, 0): the origin moves at omega x (0 - c) = (0, -1)
  CHECK(o.v == doctest::Approx(0));
  CHECK(o.vn == doctest::Approx(-1));
  CHECK(o.omega == 2);
}
