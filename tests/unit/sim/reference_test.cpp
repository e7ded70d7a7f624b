// The reference read whole: every row checked up front, times on the reference's own axis.
#include <doctest/doctest.h>

#include <sstream>

#include "rig/sim/reference.hpp"

namespace {

rig::sim::Reference read(const std::string& csv) {
  std::istringstream in(csv);
  rig::io::CsvReader reader(in, "ref.csv");
  return rig::sim::Reference(reader);
}

// n rows t = t0 + i * step (product, or summed row by row when `summed`), x = t
std::string rows(int n, double t0, double step, bool summed) {
  std::ostringstream s;
  s.precision(17);
  s << "t,x,y,theta,vx,vy,omega\n";
  double t = t0;
  for (int i = 0; i < n; ++i) {
    const double ti = summed ? t : t0 + i * step;
    s << ti << ',' << ti << ",0,0,0,0,0\n";
    t += step;
  }
  return s.str();
}

} // namespace

TEST_CASE("a bad last row of a long reference fails when it is read, naming its line") {
  std::string csv = rows(20000, 0, 0.1, false);
  csv += "2000,nan,0,0,0,0,0\n";
  try {
    (void)read(csv);
    FAIL("the NaN was not found");
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::data);
    CHECK(e.where().line == 20002);
  }
}

TEST_CASE("the time axis starts at the first row: at(0) is row 0, at(duration) the last row") {
  const auto ref = read(rows(11, 5.0, 0.1, false));
  CHECK(ref.t0_s() == 5.0);
  double s[6];
  REQUIRE(ref.at(0.0, s));
  CHECK(s[0] == 5.0);
  REQUIRE(ref.at(ref.duration_s(), s));
  CHECK(s[0] == doctest::Approx(6.0).epsilon(1e-15));
  // halfway between two rows: linear
  REQUIRE(ref.at(0.25, s));
  CHECK(s[0] == doctest::Approx(5.25).epsilon(1e-12));
  // a rounding error past the last row is on it; a millisecond past is beyond it
  CHECK(ref.at(ref.duration_s() + 1e-12, s));
  CHECK_FALSE(ref.at(ref.duration_s() + 1e-3, s));
}

TEST_CASE("ticks: every 10 ms tick on the reference, the same whether t was summed or multiplied") {
  for (const int n : {2, 11, 51, 201, 970, 10001}) {
    CAPTURE(n);
    const auto exact = read(rows(n, 0, 0.1, false));
    const auto summed = read(rows(n, 0, 0.1, true));
    // n rows 0.1 s apart hold 10 (n - 1) periods of 10 ms and the tick at 0
    CHECK(exact.ticks(0.01) == 10 * (n - 1) + 1);
    CHECK(summed.ticks(0.01) == exact.ticks(0.01));
    // the last tick answers with the last row
    double s[6];
    REQUIRE(summed.at(static_cast<double>(summed.ticks(0.01) - 1) * 0.01, s));
    CHECK(s[0] == doctest::Approx(0.1 * (n - 1)).epsilon(1e-12));
  }
  // a reference shorter than a period still has its first sample
  CHECK(read("t,x,y,theta,vx,vy,omega\n0,0,0,0,0,0,0\n0.004,0,0,0,0,0,0\n").ticks(0.01) == 1);
}
