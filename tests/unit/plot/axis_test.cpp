// Nice ticks: 1-2-5 steps, ticks inside the range, labels in one format that tell ticks apart.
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
    CHECK(t.values.size() >= 2); // a scale, even when the target step leaves one tick
    CHECK(t.values.size() <= std::max<std::size_t>(static_cast<std::size_t>(n) + 2, 5));
    CHECK(static_cast<double>(t.values.size()) >= n / 2.5 - 1);
    for (double v : t.values) {
      CHECK(v >= r.lo - 1e-9 * span);
      CHECK(v <= r.hi + 1e-9 * span);
      CHECK(std::fabs(v / t.step - std::round(v / t.step)) < 1e-6);
    }
  }
}

namespace {

// the part of a label after the decimal point, up to an exponent
std::size_t decimals(const std::string& l) {
  const auto dot = l.find('.');
  if (dot == std::string::npos) return 0;
  return l.find('e') == std::string::npos ? l.size() - dot - 1 : l.find('e') - dot - 1;
}

// what every axis's labels must be: one notation, one count of decimals, zero as "0", each
// reading back to its tick within a tenth of the step, all told apart
void check_axis(const Ticks& t) {
  const auto labels = tick_labels(t);
  REQUIRE(labels.size() == t.values.size());
  std::set<std::string> apart;
  std::set<bool> notations;
  std::set<std::size_t> places;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const std::string& l = labels[i];
    INFO("tick " << t.values[i] << " label " << l << " step " << t.step);
    apart.insert(l);
    if (t.values[i] == 0) {
      CHECK(l == "0");
      continue;
    }
    CHECK(l.find_first_not_of("-0.") != std::string::npos); // no "0.000" for a tick that is not 0
    notations.insert(l.find('e') != std::string::npos);
    places.insert(decimals(l));
    CHECK(std::fabs(std::stod(l) - t.values[i]) <= t.step * 0.1);
  }
  CHECK(apart.size() == labels.size());
  CHECK(notations.size() <= 1);
  CHECK(places.size() <= 1);
}

} // namespace

TEST_CASE("tick labels of an axis share one format, with the fewest digits that tell them apart") {
  auto labels = [](Range r, double n) { return tick_labels(nice_ticks(r, n)); };
  CHECK(labels({0, 1}, 2) == std::vector<std::string>{"0", "0.5", "1.0"});
  CHECK(labels({0, 40}, 2) == std::vector<std::string>{"0", "20", "40"});
  CHECK(labels({-0.1, 0.1}, 2) == std::vector<std::string>{"-0.1", "0", "0.1"});
  CHECK(labels({0, 4e6}, 2) == std::vector<std::string>{"0", "2e+06", "4e+06"});
  CHECK(labels({1, 2e5}, 2) == std::vector<std::string>{"100000", "200000"});
  // near 1e6 with a small step: fixed decimals, not 1.00000005e+06
  CHECK(labels({1e6, 1e6 + 0.1}, 2) == std::vector<std::string>{"1000000.00", "1000000.05", "1000000.10"});
  // small numbers: exponents on every tick, and zero as 0, not 0.000000
  CHECK(labels({0, 1e-5}, 2) == std::vector<std::string>{"0", "5e-06", "1e-05"});
  CHECK(labels({0, 1.5e-5}, 3) == std::vector<std::string>{"0", "5.0e-06", "1.0e-05", "1.5e-05"});
  CHECK(tick_labels({0.1, {-1e-17}}) == std::vector<std::string>{"0"});
  for (const Range r : {Range{1e6, 1e6 + 0.1}, Range{0, 1.5e-5}, Range{-3e-7, 2e-7}, Range{999990, 1000020},
                        Range{-1e12, 1e12}, Range{0.001, 0.0013}, Range{-5, 5}})
    for (double n : {2.0, 5.0, 11.0}) check_axis(nice_ticks(r, n));
}

TEST_CASE("tick labels hold for random axes") {
  std::mt19937_64 rng(rig::test::seed());
  std::uniform_real_distribution<double> log_centre(-9, 9), log_span(-6, 3), target(2, 12), sign(-1, 1);
  for (std::size_t i = 0; i < rig::test::cases(2000); ++i) {
    const double c = (sign(rng) < 0 ? -1 : 1) * std::pow(10.0, log_centre(rng));
    const double span = std::fabs(c) * std::pow(10.0, log_span(rng));
    const Range r{c - span / 2, c + span / 2};
    INFO("seed " << rig::test::seed() << " range " << r.lo << " " << r.hi);
    check_axis(nice_ticks(r, target(rng)));
  }
}

TEST_CASE("padded ranges give points and flat lines a visible span") {
  CHECK(padded({2, 2}, 0.05).lo < 2);
  CHECK(padded({2, 2}, 0.05).hi > 2);
  CHECK(padded({0, 0}, 0.05).span() == doctest::Approx(2));
  CHECK(padded({0, 10}, 0.05).lo == doctest::Approx(-0.5));
  CHECK(padded({0, 10}, 0).hi == doctest::Approx(10));
  // a single value far from zero: a range around it, with ticks on either side
  const Range one = padded({1e6, 1e6}, 0.05);
  CHECK(one.lo < 1e6);
  CHECK(one.hi > 1e6);
  CHECK(nice_ticks(one, 4).values.size() >= 2);
}
