#include <doctest/doctest.h>

#include <cmath>

#include "fixture.hpp"
#include "rig/io/error.hpp"
#include "rig/traj/path.hpp"

using namespace rig::traj;

namespace {
// Simpson's rule on n intervals: an independent arc length of the sine between x0 and x1
// (y = 0.5 cos x - 0.5, |r'(x)| = sqrt(1 + 0.25 sin^2 x))
double sine_length(double x0, double x1, int n = 64) {
  const auto f = [](double x) { return std::sqrt(1 + 0.25 * std::sin(x) * std::sin(x)); };
  const double h = (x1 - x0) / n;
  double sum = f(x0) + f(x1);
  for (int i = 1; i < n; ++i) sum += f(x0 + i * h) * (i % 2 == 1 ? 4 : 2);
  return sum * h / 3;
}
} // namespace

TEST_CASE("arc length of the thesis's sine and parabola equals Octave's integral") {
  const auto t = rig::test::fixture("arc_length.csv");
  const auto sine = make_arc_length_path(make_sine_curve(0.1, 0.5, 0.1, 25));
  const auto parabola = make_arc_length_path(make_parabola_curve(0.1, 0.03, 25));
  CHECK(std::fabs(sine->length() / rig::test::column_value(t, "sine_m", 0) - 1) < 1e-12);
  CHECK(std::fabs(parabola->length() / rig::test::column_value(t, "parabola_m", 0) - 1) < 1e-12);
  // the thesis's number, to its printed digits
  CHECK(std::fabs(sine->length() - 2.677993) < 5e-7);
}

TEST_CASE("parabola length equals the closed form") {
  // integral of sqrt(a^2 + (2k tau)^2): with u = 2k tau / a, (a^2/(2k)) * (u sqrt(1+u^2) + asinh u)/2
  const double a1 = 0.3, k = 0.7 * 0.7, T = 4;
  const double u = 2 * k * T / a1;
  const double exact = a1 * a1 / (2 * k) * 0.5 * (u * std::sqrt(1 + u * u) + std::asinh(u));
  const auto p = make_arc_length_path(make_parabola_curve(a1, 0.7, T));
  CHECK(std::fabs(p->length() / exact - 1) < 1e-12);
}

TEST_CASE("inversion: the point at arc length s lies s along the curve") {
  const auto sine = make_arc_length_path(make_sine_curve(0.1, 0.5, 0.1, 25));
  double x_prev = 0, s_prev = 0;
  for (int i = 1; i <= 400; ++i) {
    const double s = sine->length() * i / 400.0;
    const PathPoint p = sine->at(s);
    // on the curve
    CHECK(std::fabs(p.p_world.y() - (0.5 * std::cos(p.p_world.x()) - 0.5)) < 1e-12);
    // the arc length between consecutive points, by an independent quadrature
    CHECK(std::fabs(sine_length(x_prev, p.p_world.x()) - (s - s_prev)) < 1e-12);
    // unit tangent along y'(x) = -0.5 sin x
    const double slope = -0.5 * std::sin(p.p_world.x());
    CHECK(std::fabs(p.tangent.y() / p.tangent.x() - slope) < 1e-12);
    CHECK(std::fabs(p.tangent.norm() - 1) < 1e-15);
    // curvature y''/(1+y'^2)^1.5
    CHECK(std::fabs(p.curvature_1pm - (-0.5 * std::cos(p.p_world.x())) / std::pow(1 + slope * slope, 1.5)) < 1e-12);
    x_prev = p.p_world.x();
    s_prev = s;
  }
  CHECK(sine->at(sine->length()).p_world.x() == 2.5);
}

TEST_CASE("dcurvature/ds matches a finite difference of the curvature") {
  const auto para = make_arc_length_path(make_parabola_curve(0.1, 0.3, 10));
  for (double s = 0.1; s < para->length() - 0.1; s += 0.37) {
    const double h = 1e-5;
    const double fd = (para->at(s + h).curvature_1pm - para->at(s - h).curvature_1pm) / (2 * h);
    CHECK(para->at(s).dcurvature_ds_1pm2 == doctest::Approx(fd).epsilon(1e-6));
  }
}

TEST_CASE("curve parameters are checked") {
  CHECK_THROWS_AS((void)make_sine_curve(0, 0.5, 0.1, 25), rig::Error);
  CHECK_THROWS_AS((void)make_sine_curve(0.1, 0.5, 0.1, 0), rig::Error);
  CHECK_THROWS_AS((void)make_parabola_curve(0.1, std::nan(""), 1), rig::Error);
}
