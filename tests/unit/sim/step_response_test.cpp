// Settle and rise times of sampled responses against a linear underdamped step response whose
// crossing times are found on the analytic curve itself.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

#include "rig/sim/step_response.hpp"

using rig::sim::step_response;

namespace {

// y(t) = 1 - e^(-zeta wn t) (cos wd t + zeta / sqrt(1 - zeta^2) sin wd t): the unit step
// response of wn^2 / (s^2 + 2 zeta wn s + wn^2)
struct Underdamped {
  double wn, zeta;
  [[nodiscard]] double operator()(double t) const {
    const double wd = wn * std::sqrt(1 - zeta * zeta);
    return 1 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
  }
};

// where f changes sign in [a, b], to 1e-15 s
double root(const std::function<double(double)>& f, double a, double b) {
  const double fa = f(a);
  for (int i = 0; i < 200 && b - a > 1e-15; ++i) {
    const double m = 0.5 * (a + b);
    ((f(m) > 0) == (fa > 0) ? a : b) = m;
  }
  return 0.5 * (a + b);
}

// the first and last times y crosses `level` (first) and leaves the band (last), scanned on a
// 10 us grid and refined by bisection on the analytic curve
double first_crossing(const Underdamped& y, double level, double t_end) {
  for (double t = 0; t < t_end; t += 1e-5)
    if (y(t + 1e-5) >= level) return root([&](double s) { return y(s) - level; }, t, t + 1e-5);
  return -1;
}
double last_band_exit(const Underdamped& y, double band, double t_end) {
  for (double t = t_end; t > 0; t -= 1e-5)
    if (std::abs(y(t - 1e-5) - 1) > band) return root([&](double s) { return std::abs(y(s) - 1) - band; }, t - 1e-5, t);
  return 0;
}

struct Sampled {
  std::vector<double> t, y;
};
Sampled sample(const Underdamped& y, double period, double t_end) {
  Sampled s;
  for (int k = 0; k * period <= t_end + 1e-12; ++k) {
    s.t.push_back(k * period);
    s.y.push_back(y(k * period));
  }
  s.y.back() = 1; // the response has settled at its final value
  return s;
}

} // namespace

TEST_CASE("an underdamped response sampled at 1 ms: settle and rise within 0.1 ms of the analytic crossings") {
  for (double zeta : {0.2, 0.44, 0.7}) {
    const Underdamped y{45.0, zeta};
    const double t_end = 3.0;
    const Sampled s = sample(y, 1e-3, t_end);
    const auto r = step_response(s.t, s.y);
    INFO("zeta ", zeta);
    CHECK(r.y0 == 0.0);
    CHECK(r.yf == 1.0);
    CHECK(std::abs(r.settle_time_s - last_band_exit(y, 0.02, t_end)) < 1e-4);
    REQUIRE(r.rise_time_s);
    CHECK(std::abs(*r.rise_time_s - first_crossing(y, 0.98, t_end)) < 1e-4);
    // the overshoot of a second-order system: e^(-pi zeta / sqrt(1 - zeta^2))
    CHECK(r.overshoot == doctest::Approx(std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta))).epsilon(1e-3));
  }
}

TEST_CASE("a falling response (released from an angle towards zero) is measured the same way") {
  const Underdamped y{45.0, 0.44};
  Sampled s = sample(y, 1e-3, 3.0);
  for (double& v : s.y) v = 0.5 - 0.5 * v; // from 0.5 down to 0
  const auto r = step_response(s.t, s.y);
  CHECK(std::abs(r.settle_time_s - last_band_exit(y, 0.02, 3.0)) < 1e-4);
  REQUIRE(r.rise_time_s);
  CHECK(std::abs(*r.rise_time_s - first_crossing(y, 0.98, 3.0)) < 1e-4);
}

TEST_CASE("settle and rise: the band and the level are what is asked for") {
  // a ramp from 0 to 1 over 1 s, then flat: 98 % at 0.98 s, inside 2 % from 0.98 s
  std::vector<double> t, y;
  for (int k = 0; k <= 2000; ++k) {
    t.push_back(k * 1e-3);
    y.push_back(std::min(1.0, k * 1e-3));
  }
  const auto r = step_response(t, y);
  CHECK(r.settle_time_s == doctest::Approx(0.98).epsilon(1e-9));
  CHECK(*r.rise_time_s == doctest::Approx(0.98).epsilon(1e-9));
  const auto r10 = step_response(t, y, 0.1, 0.5);
  CHECK(r10.settle_time_s == doctest::Approx(0.9).epsilon(1e-9));
  CHECK(*r10.rise_time_s == doctest::Approx(0.5).epsilon(1e-9));
  CHECK(r.overshoot == 0.0);
}

TEST_CASE("times count from the first sample") {
  std::vector<double> t = {5.0, 5.5, 6.0}, y = {0.0, 1.0, 1.0};
  const auto r = step_response(t, y);
  CHECK(*r.rise_time_s == doctest::Approx(0.49));
  CHECK(r.settle_time_s == doctest::Approx(0.49));
}

TEST_CASE("a response that never moves, or too few samples, is refused") {
  const std::vector<double> t = {0, 1, 2}, flat = {1, 1, 1};
  CHECK_THROWS_AS(step_response(t, flat), std::invalid_argument);
  const std::vector<double> one = {0};
  CHECK_THROWS_AS(step_response(one, one), std::invalid_argument);
  const std::vector<double> two = {0, 1};
  CHECK_THROWS_AS(step_response(t, two), std::invalid_argument);
}
