// Nice ticks: 1-2-5 steps, ticks inside the range, labels that tell ticks apart.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <set>

#include "rig/plot/axis.hpp"
#include "support/seed.hpp"

using namespace rig::plot;

TEST_CASE("nice_step is the smallest 1, 2 or 5 times a power of ten not below the raw step") {
  CHECK(nice_step(0.13) == doctest::Approx(0.2));
  CHECK(nice_step(0.2) == doctest::Approx(0.2));
  CHECK(nice_step(3) == doctest::Approx(5));
  CHECK(nice_step(7) == doctest::Approx(10));
  CHECK(nice_step(1e-7) == doctest::Approx(1e-7));
  std::mt19937_64 rng(rig::test::seed());
  std::uniform_real_distribution<double> exponent(-12, 12);
  for (std::size_t i = 0; i < rig::test::cases(2000); ++i) {
    const double raw = std::pow(10.0, exponent(rng));
    const double s = nice_step(raw);
    INFO("seed " << rig::test::seed() << " raw " << raw);
    CHECK(s >= raw * (1 - 1e-9));
    CHECK(s < raw * 2.5 * (1 + 1e-9));
    const double mantissa = s / std::pow(10.0, std::floor(std::log10(s) + 1e-12));
    CHECK((std::fabs(mantissa - 1) < 1e-9 || std::fabs(mantissa - 2) < 1e-9 || std::fabs(mantissa - 5) < 1e-9 ||
           std::fabs(mantissa - 10) < 1e-9));
  }
}

TEST_CASE("nice_ticks are multiples of the step inside the range, about as many as asked") {
  std::mt19937_64 rng(rig::test::seed());
  std::uniform_real_distribution<double> centre(-1e3, 1e3), log_span(-6, 6), target(2, 12);
  for (std::size_t i = 0; i < rig::test::cases(2000); ++i) {
    const double c = centre(rng), span = std::pow(10.0, log_span(rng)), n = target(rng);
    const Range r{c - span / 2, c + span / 2};
    const Ticks t = nice_ticks(r, n);
    INFO("seed " << rig::test::seed() << " range " << r.lo << " " << r.hi << " target " << n);
    REQUIRE(!t.values.empty());
    CHECK(t.values.size() <= static_cast<std::size_t>(n) + 2);
    CHECK(static_cast<double>(t.values.size()) >= n / 2.5 - 1);
    std::set<std::string> labels;
    for (double v : t.values) {
      CHECK(v >= r.lo - 1e-9 * span);
      CHECK(v <= r.hi + 1e-9 * span);
      CHECK(std::fabs(v / t.step - std::round(v / t.step)) < 1e-6);
      const std::string l = tick_label(v, t.step);
      const bool negative_zero = l.rfind("-0", 0) == 0 && l.find_first_not_of("-0.") == std::string::npos;
      CHECK(!negative_zero);
      labels.insert(l);
    }
    CHECK(labels.size() == t.values.size()); // every tick is told apart
  }
}

TEST_CASE("tick labels have as many decimals as the step") {
  CHECK(tick_label(0.5, 0.5) == "0.5");
  CHECK(tick_label(0, 0.5) == "0.0");
  CHECK(tick_label(-1e-17, 0.1) == "0.0");
  CHECK(tick_label(20, 10) == "20");
  CHECK(tick_label(0.25, 0.05) == "0.25");
  CHECK(tick_label(2e6, 1e6) == "2e+06");
  CHECK(tick_label(3e-5, 1e-5) == "3e-05");
}

TEST_CASE("padded ranges give points and flat lines a visible span") {
  CHECK(padded({2, 2}, 0.05).lo < 2);
  CHECK(padded({2, 2}, 0.05).hi > 2);
  CHECK(padded({0, 0}, 0.05).span() == doctest::Approx(2));
  CHECK(padded({0, 10}, 0.05).lo == doctest::Approx(-0.5));
  CHECK(padded({0, 10}, 0).hi == doctest::Approx(10));
}
