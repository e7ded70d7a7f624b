// write_shortest() must give the bytes fmt::format("{}") gives (doc/design.md: numbers print as
// fmt::format("{}")), on every kind of double: random bit patterns over all exponents, short
// decimals like the ones tables hold, whole numbers, and the edges of the fixed/exponent layout.
#include <doctest/doctest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include <fmt/format.h>

#include "rig/io/number_text.hpp"
#include "support/seed.hpp"

namespace {

std::string shortest(double v) {
  char text[rig::io::max_number_chars];
  return {text, rig::io::write_shortest(text, v)};
}

// fmt's text, with -0 as "0" (the tables' rule)
std::string reference(double v) { return v == 0.0 ? std::string("0") : fmt::format("{}", v); }

} // namespace

TEST_CASE("shortest number text: the edges of the layout") {
  const double edges[] = {0.0, -0.0, 1.0, -1.0, 0.1, 0.5, 1e-4, 9.9999e-5, 1e-5, 0.00012345, 123.456, 1e15, 1e15 - 1,
                          999999999999999.9, 1e15 + 2, 9999999999999998.0, 1e16, 1.5e16, 1e21, 1e22, 1e23, 1e100,
                          1e-100, 1e300, 5e-324, 2.2250738585072014e-308, std::numeric_limits<double>::max(),
                          std::numeric_limits<double>::min(), std::numeric_limits<double>::denorm_min(),
                          std::numeric_limits<double>::epsilon(), 9007199254740993.0, 0.3, 2.0 / 3.0, 1.0 / 3.0,
                          -1.2345678901234567e-5, 4.35e-3, 6.02214076e23};
  for (double v : edges) {
    CAPTURE(v);
    CHECK(shortest(v) == reference(v));
    CHECK(shortest(-v) == reference(-v));
  }
  CHECK(shortest(std::numeric_limits<double>::quiet_NaN()) == "nan");
  CHECK(shortest(std::numeric_limits<double>::infinity()) == "inf");
  CHECK(shortest(-std::numeric_limits<double>::infinity()) == "-inf");
}

TEST_CASE("shortest number text: random doubles read back exactly and match fmt") {
  std::mt19937_64 rng(rig::test::seed());
  std::uniform_int_distribution<std::uint64_t> bits;
  std::uniform_int_distribution<int> places(0, 9);
  std::uniform_int_distribution<std::int64_t> whole(-2000000000000000000, 2000000000000000000);
  const std::size_t n = rig::test::cases(300000);
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < n && mismatches < 10; ++i) {
    // any finite bit pattern; a decimal with up to nine places (like t = 0.001 k); a whole number
    double b = std::bit_cast<double>(bits(rng));
    if (!std::isfinite(b)) b = 1.0;
    const double dec = static_cast<double>(whole(rng) % 100000000000) / std::pow(10.0, places(rng));
    const double w = static_cast<double>(whole(rng) >> places(rng) * 6);
    for (double v : {b, dec, w}) {
      const std::string s = shortest(v);
      double back = 0;
      std::from_chars(s.data(), s.data() + s.size(), back);
      if (s != reference(v) || back != v) {
        ++mismatches;
        MESSAGE(fmt::format("{:a}: rig \"{}\" fmt \"{}\"", v, s, reference(v)));
      }
    }
  }
  CHECK(mismatches == 0);
}
