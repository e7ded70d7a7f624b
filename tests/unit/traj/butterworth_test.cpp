#include <doctest/doctest.h>

#include <cmath>

#include "fixture.hpp"
#include "rig/io/error.hpp"
#include "rig/traj/butterworth.hpp"

using namespace rig::traj;

TEST_CASE("butter(2, fc/(fs/2)) equals Octave's to 1e-12") {
  const auto t = rig::test::fixture("butter.csv");
  REQUIRE(t.rows() == 6);
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const Filter f = butter_lowpass(2, rig::test::column_value(t, "cutoff_hz", r), rig::test::column_value(t, "rate_hz", r));
    REQUIRE(f.b.size() == 3);
    REQUIRE(f.a.size() == 3);
    const char* b_names[] = {"b0", "b1", "b2"};
    const char* a_names[] = {"a0", "a1", "a2"};
    for (std::size_t i = 0; i < 3; ++i) {
      CHECK(std::fabs(f.b[i] - rig::test::column_value(t, b_names[i], r)) < 1e-12);
      CHECK(std::fabs(f.a[i] - rig::test::column_value(t, a_names[i], r)) < 1e-12);
    }
  }
}

TEST_CASE("filtfilt equals Octave signal's filtfilt to 1e-12") {
  const auto t = rig::test::fixture("filtfilt.csv");
  REQUIRE(t.rows() == 200);
  const std::vector<double>& x = t.data[*t.find("x")];
  const std::pair<const char*, double> cases[] = {{"y_1hz", 1.0}, {"y_0p2hz", 0.2}, {"y_3hz", 3.0}};
  for (const auto& [name, fc] : cases) {
    const char* column = name; // a plain variable: INFO's lambda cannot capture a structured binding (C++20)
    const std::vector<double> y = filtfilt(butter_lowpass(2, fc, 10), x);
    const std::vector<double>& want = t.data[*t.find(column)];
    REQUIRE(y.size() == want.size());
    double worst = 0;
    for (std::size_t k = 0; k < y.size(); ++k) worst = std::max(worst, std::fabs(y[k] - want[k]));
    INFO(column);
    CHECK(worst < 1e-12);
  }
}

TEST_CASE("filtfilt keeps a constant (steady-state initial conditions: no start-up transient)") {
  const std::vector<double> c(50, 3.5);
  for (double v : filtfilt(butter_lowpass(2, 1, 10), c)) CHECK(v == doctest::Approx(3.5).epsilon(1e-12));
}

TEST_CASE("the cutoff must lie below Nyquist; filtfilt needs more than 3*(n-1) samples") {
  CHECK_THROWS_AS((void)butter_lowpass(2, 5, 10), rig::Error);
  CHECK_THROWS_AS((void)butter_lowpass(2, 0, 10), rig::Error);
  // the thesis's slip: 1 Hz is fine at 10 Hz, but a "100 Hz" design would call it 0.02 of Nyquist
  CHECK(butter_lowpass(2, 1, 10).b[0] != doctest::Approx(butter_lowpass(2, 1, 100).b[0]));
  const std::vector<double> six(6, 1.0);
  CHECK_THROWS_AS((void)filtfilt(butter_lowpass(2, 1, 10), six), rig::Error);
}

TEST_CASE("gradient: central differences inside, one-sided at the ends") {
  const std::vector<double> x = {0, 1, 4, 9, 16};
  const auto d = gradient(x, 0.5);
  CHECK(d[0] == 2);
  CHECK(d[1] == 4);
  CHECK(d[2] == 8);
  CHECK(d[4] == 14);
}
