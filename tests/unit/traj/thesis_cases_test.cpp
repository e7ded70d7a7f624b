// The thesis's cases: each shape sampled as gen-trajectory samples it, checked
// against geometry and profile formulas computed here independently.
#include <doctest/doctest.h>

#include <cmath>
#include <algorithm>
#include <sstream>

#include "fixture.hpp"
#include "rig/traj/generate.hpp"

using namespace rig::traj;

namespace {

std::vector<Sample> run(GenTrajectoryOptions o) {
  std::istringstream none;
  return sample_all(make_plan(o, none, "<stdin>"));
}

double speed(const Sample& s) { return std::hypot(s.vx, s.vy); }

// the trapezoid of Trajectory_form (thesis Appendix A.2): s and v at t for length L
struct Trapezoid {
  double L, vmax, amax;
  [[nodiscard]] double t_ramp() const { return vmax / amax; }
  [[nodiscard]] double total() const { return 2 * t_ramp() + (L - vmax * vmax / amax) / vmax; }
  [[nodiscard]] double v(double t) const {
    if (t < t_ramp()) return amax * t;
    if (t < total() - t_ramp()) return vmax;
    return t < total() ? amax * (total() - t) : 0.0;
  }
  [[nodiscard]] double s(double t) const {
    if (t < t_ramp()) return amax * t * t / 2;
    if (t < total() - t_ramp()) return vmax * vmax / amax / 2 + vmax * (t - t_ramp());
    return t < total() ? L - amax * (total() - t) * (total() - t) / 2 : L;
  }
};

// Simpson arc length of y = 0.5 cos x - 0.5 between two x
double sine_length(double x0, double x1) {
  const auto f = [](double x) { return std::sqrt(1 + 0.25 * std::sin(x) * std::sin(x)); };
  const int n = 32;
  const double h = (x1 - x0) / n;
  double sum = f(x0) + f(x1);
  for (int i = 1; i < n; ++i) sum += f(x0 + i * h) * (i % 2 == 1 ? 4 : 2);
  return sum * h / 3;
}

} // namespace

TEST_CASE("thesis sine: a1 0.1, a2 0.5, omega 0.1, t-end 25, vmax 0.06, amax 0.002, dt 0.1, duration 100") {
  GenTrajectoryOptions o;
  o.shape = Shape::sine;
  o.a1 = 0.1, o.a2 = 0.5, o.omega = 0.1, o.t_end = 25;
  o.limits.v_max = 0.06, o.limits.a_max = 0.002;
  o.period_s = 0.1, o.duration_s = 100;
  const auto samples = run(o);
  // the exact path length: Octave's integral, and the thesis's 2.677993 m
  const double L = rig::test::column_value(rig::test::fixture("arc_length.csv"), "sine_m", 0);
  CHECK(std::fabs(L - 2.677993) < 5e-7);
  const Trapezoid trap{L, 0.06, 0.002};
  CHECK(trap.t_ramp() == doctest::Approx(30).epsilon(1e-15));
  CHECK(trap.total() == doctest::Approx(60 + (L - 1.8) / 0.06).epsilon(1e-15));
  std::istringstream none;
  const Plan plan = make_plan(o, none, "<stdin>");
  CHECK(std::fabs(Sampler(plan).motion_time_s() - (60 + (L - 1.8) / 0.06)) < 1e-12);
  // samples every 0.1 s from 0 to 100
  REQUIRE(samples.size() == 1001);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Sample& s = samples[k];
    CHECK(s.t == doctest::Approx(0.1 * static_cast<double>(k)).epsilon(1e-15));
    // on y = 0.5 cos(x) - 0.5
    CHECK(std::fabs(s.y - (0.5 * std::cos(s.x) - 0.5)) < 1e-9);
    // |v| and s follow the trapezoid exactly
    CHECK(std::fabs(speed(s) - trap.v(s.t)) < 1e-12);
    CHECK(std::fabs(s.s - trap.s(s.t)) < 1e-12);
    // the velocity points along the curve, the acceleration is tangential + v^2 k normal
    const double slope = -0.5 * std::sin(s.x);
    const double kappa = -0.5 * std::cos(s.x) / std::pow(1 + slope * slope, 1.5);
    const Vec2 T = Vec2(1, slope).normalized(), N(-T.y(), T.x());
    const double a_t = s.t < 30 ? 0.002 : (s.t < trap.total() - 30 ? 0 : (s.t < trap.total() ? -0.002 : 0));
    CHECK(std::fabs(Vec2(s.vx, s.vy).dot(N)) < 1e-15);
    const bool switching = std::fabs(s.t - 30) < 1e-9 || std::fabs(s.t - (trap.total() - 30)) < 1e-9;
    if (!switching) CHECK(std::fabs(Vec2(s.ax, s.ay).dot(T) - a_t) < 1e-13);
    CHECK(std::fabs(Vec2(s.ax, s.ay).dot(N) - trap.v(s.t) * trap.v(s.t) * kappa) < 1e-13);
    // tangent heading
    CHECK(std::fabs(s.theta - std::atan(slope)) < 1e-12);
    CHECK(std::fabs(s.omega - kappa * trap.v(s.t)) < 1e-13);
    // the distance between samples is the true arc length between their points
    if (k > 0) CHECK(std::fabs(sine_length(samples[k - 1].x, s.x) - (s.s - samples[k - 1].s)) < 1e-12);
  }
  // end pose exact, held at rest
  const Sample& end = samples.back();
  CHECK(end.x == 2.5);
  CHECK(end.y == 0.5 * std::cos(2.5) - 0.5);
  CHECK(std::fabs(end.s - L) <= 1e-12 * L);
  CHECK(end.theta == doctest::Approx(std::atan(-0.5 * std::sin(2.5))).epsilon(1e-15));
  CHECK((end.vx == 0 && end.vy == 0 && end.ax == 0 && end.ay == 0 && end.omega == 0));
}

TEST_CASE("line: points on the segment, trapezoid, triangle, exact end") {
  GenTrajectoryOptions o;
  o.shape = Shape::line;
  o.from = {1, 1}, o.to = {3, 2};
  o.limits.v_max = 0.5, o.limits.a_max = 0.2, o.period_s = 0.05;
  const double L = std::sqrt(5.0);
  const Trapezoid trap{L, 0.5, 0.2};
  const auto samples = run(o);
  for (const Sample& s : samples) {
    CHECK(std::fabs((s.x - 1) * 1 - (s.y - 1) * 2) < 1e-14);
    CHECK(std::fabs(speed(s) - trap.v(s.t)) < 1e-12);
    CHECK(std::fabs(s.s - trap.s(s.t)) < 1e-12);
    CHECK(s.theta == doctest::Approx(std::atan2(1, 2)));
  }
  CHECK(samples.back().x == 3);
  CHECK(samples.back().y == 2);
  CHECK(samples.back().t >= trap.total());
  CHECK(samples.back().t < trap.total() + 0.05);
  // a short line never reaches vmax: a triangle of peak sqrt(a L)
  o.to = {1.5, 1};
  const auto tri = run(o);
  double peak = 0;
  for (const Sample& s : tri) peak = std::max(peak, speed(s));
  CHECK(peak <= std::sqrt(0.2 * 0.5) + 1e-15);
  CHECK(peak > std::sqrt(0.2 * 0.5) - 0.2 * 0.05);
}

TEST_CASE("arc through three points and by center: on the circle, trapezoid, exact end") {
  GenTrajectoryOptions o;
  o.shape = Shape::arc;
  o.through = {{0, 0}, {1, 1}, {2, 0}};
  o.limits.v_max = 0.3, o.limits.a_max = 0.1, o.period_s = 0.1;
  const Trapezoid trap{M_PI, 0.3, 0.1};
  const auto samples = run(o);
  for (const Sample& s : samples) {
    CHECK(std::fabs(std::hypot(s.x - 1, s.y) - 1) < 1e-14);
    CHECK(std::fabs(speed(s) - trap.v(s.t)) < 1e-12);
    // clockwise at radius 1: omega = -v, centripetal v^2 toward the center
    CHECK(std::fabs(s.omega + trap.v(s.t)) < 1e-12);
    CHECK(std::fabs(Vec2(s.ax, s.ay).dot(Vec2(1 - s.x, -s.y)) - trap.v(s.t) * trap.v(s.t)) < 1e-12);
  }
  CHECK(std::fabs(samples.back().x - 2) < 1e-15);
  CHECK(std::fabs(samples.back().y) < 1e-15);
  CHECK(samples.back().theta == doctest::Approx(-M_PI / 2));
  GenTrajectoryOptions c = o;
  c.through.clear();
  c.center = Vec2(0, 0), c.radius_m = 2, c.start_rad = 0, c.sweep_rad = M_PI / 2;
  const auto quarter = run(c);
  CHECK(quarter.back().s == doctest::Approx(M_PI).epsilon(1e-15));
  CHECK(std::fabs(quarter.back().x) < 1e-15);
  CHECK(quarter.back().y == 2);
}

TEST_CASE("polyline with blended corners: one motion, tangent-continuous, exact end") {
  GenTrajectoryOptions o;
  o.shape = Shape::polyline;
  o.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  o.blend_radius_m = 0.25;
  o.limits.v_max = 0.2, o.limits.a_max = 0.1, o.period_s = 0.02;
  const double L = 3 - 4 * 0.25 + 2 * (0.25 * M_PI / 2);
  const Trapezoid trap{L, 0.2, 0.1};
  const auto samples = run(o);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    CHECK(std::fabs(speed(samples[k]) - trap.v(samples[k].t)) < 1e-12);
    // heading changes smoothly: at most v*dt/r per sample
    if (k > 0) CHECK(std::fabs(samples[k].theta - samples[k - 1].theta) <= 0.2 * 0.02 / 0.25 * (1 + 1e-9));
  }
  CHECK(samples.back().x == 0);
  CHECK(samples.back().y == 1);
  CHECK(samples.back().theta == doctest::Approx(M_PI));
  // without a radius the motion stops at each corner: three rest-to-rest legs
  o.blend_radius_m = 0;
  const auto sharp = run(o);
  const Trapezoid leg{1, 0.2, 0.1};
  CHECK(sharp.back().t == doctest::Approx(3 * leg.total()).epsilon(0.02 / (3 * leg.total())));
  CHECK(speed(*std::min_element(sharp.begin() + 5, sharp.end() - 5, [&](const Sample& a, const Sample& b) {
    return std::fabs(a.t - leg.total()) < std::fabs(b.t - leg.total());
  })) < 0.1 * 0.02 + 1e-12);
}

TEST_CASE("thesis parabola: on y = (a2/a1)^2 x^2, trapezoid, exact end") {
  GenTrajectoryOptions o;
  o.shape = Shape::parabola;
  o.a1 = 0.1, o.a2 = 0.03, o.t_end = 25;
  o.limits.v_max = 0.06, o.limits.a_max = 0.002, o.period_s = 0.1;
  const double L = rig::test::column_value(rig::test::fixture("arc_length.csv"), "parabola_m", 0);
  const Trapezoid trap{L, 0.06, 0.002};
  const auto samples = run(o);
  for (const Sample& s : samples) {
    CHECK(std::fabs(s.y - 0.09 * s.x * s.x) < 1e-9);
    CHECK(std::fabs(speed(s) - trap.v(s.t)) < 1e-12);
    CHECK(std::fabs(s.s - trap.s(s.t)) < 1e-11);
  }
  CHECK(samples.back().x == 2.5);
  CHECK(samples.back().y == doctest::Approx(0.03 * 0.03 * 625).epsilon(1e-15));
}

TEST_CASE("thesis rotation (7.2.1): 30 degrees, alpha 0.015 rad/s^2, omega 0.075 rad/s") {
  GenTrajectoryOptions o;
  o.shape = Shape::rotate;
  o.angle_rad = M_PI / 6, o.heading.omega_max = 0.075, o.heading.alpha_max = 0.015, o.period_s = 0.1;
  o.at = {0.5, -0.25};
  const auto samples = run(o);
  // ramps of 5 s (eq. 7.2.2) covering 0.1875 rad each, then a cruise at 0.075
  const Trapezoid trap{M_PI / 6, 0.075, 0.015};
  CHECK(trap.t_ramp() == doctest::Approx(5));
  for (const Sample& s : samples) {
    CHECK(std::fabs(s.theta - trap.s(s.t)) < 1e-12);
    CHECK(std::fabs(s.omega - trap.v(s.t)) < 1e-12);
    CHECK((s.x == 0.5 && s.y == -0.25 && s.vx == 0 && s.vy == 0));
  }
  CHECK(samples.back().theta == M_PI / 6);
  CHECK(samples.back().omega == 0);
}

TEST_CASE("jerk limit with --jmax: jerk, acceleration and speed within limits, exact end") {
  GenTrajectoryOptions o;
  o.shape = Shape::sine;
  o.limits = {.v_max = 0.06, .a_max = 0.002, .j_max = 0.0005};
  o.period_s = 0.05;
  const auto samples = run(o);
  for (std::size_t k = 1; k + 1 < samples.size(); ++k) {
    const double v0 = speed(samples[k - 1]), v1 = speed(samples[k]), v2 = speed(samples[k + 1]);
    CHECK(v1 <= 0.06 * (1 + 1e-12));
    CHECK(std::fabs(v1 - v0) <= 0.002 * 0.05 * (1 + 1e-9));
    // |second difference| <= jmax dt^2
    CHECK(std::fabs(v2 - 2 * v1 + v0) <= 0.0005 * 0.05 * 0.05 * (1 + 1e-6));
  }
  // the S-curve takes longer than the trapezoid by amax/jmax
  const double L = rig::test::column_value(rig::test::fixture("arc_length.csv"), "sine_m", 0);
  std::istringstream none;
  CHECK(Sampler(make_plan(o, none, "")).motion_time_s() == doctest::Approx(L / 0.06 + 0.06 / 0.002 + 0.002 / 0.0005).epsilon(1e-13));
  CHECK(samples.back().x == 2.5);
  CHECK(std::fabs(samples.back().s - L) <= 1e-12 * L);
}
