// write_shortest() must give the bytes fmt::format("{}") gives (doc/design.md: numbers print as
// fmt::format("{}")), on every kind of double: random bit patterns, a seeded sweep of every binary
// exponent, subnormals, powers of two (where the gap below is half the gap above), the extremes,
// ties between two as-short candidates, short decimals like the ones tables hold, whole numbers,
// and the edges of the fixed/exponent layout. Its digits are our own (Schubfach,
// lib/src/io/shortest_digits.cpp), so this is what holds them to Dragonbox's.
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

double from_bits(std::uint64_t b) { return std::bit_cast<double>(b); }

constexpr std::uint64_t fraction_mask = (std::uint64_t{1} << 52) - 1;

// counts (and shows the first few of) the values, and their negatives, whose text is not fmt's
// or does not read back to them
struct Mismatches {
  std::size_t count = 0;
  std::size_t checked = 0;
  void check(double v) {
    for (double x : {v, -v}) {
      ++checked;
      const std::string s = shortest(x);
      double back = 0;
      std::from_chars(s.data(), s.data() + s.size(), back);
      if (s != reference(x) || back != x) {
        if (++count <= 10) MESSAGE(fmt::format("{:a}: rig \"{}\" fmt \"{}\"", x, s, reference(x)));
      }
    }
  }
};

// the number of significant digits of fmt's text of v
int significant_digits(double v) {
  std::string digits;
  for (char ch : fmt::format("{}", v)) {
    if (ch == 'e') break;
    if (ch >= '0' && ch <= '9') digits += ch;
  }
  const auto first = digits.find_first_not_of('0');
  const auto last = digits.find_last_not_of('0');
  return first == std::string::npos ? 0 : static_cast<int>(last - first + 1);
}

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

TEST_CASE("shortest number text: the extremes, and values whose shortest text is 17 digits") {
  using limits = std::numeric_limits<double>;
  Mismatches m;
  for (double v : {limits::min(), limits::max(), limits::denorm_min(), limits::epsilon(), 1.0}) {
    m.check(v);
    m.check(std::nextafter(v, 0.0));
    m.check(std::nextafter(v, limits::infinity()));
  }
  CHECK(shortest(limits::max()) == "1.7976931348623157e+308");
  CHECK(shortest(limits::min()) == "2.2250738585072014e-308");
  CHECK(shortest(limits::denorm_min()) == "5e-324");
  CHECK(shortest(-limits::denorm_min()) == "-5e-324");
  CHECK(shortest(2 * limits::denorm_min()) == "1e-323");
  CHECK(shortest(0.1 + 0.2) == "0.30000000000000004");
  CHECK(shortest(1.0 + limits::epsilon()) == "1.0000000000000002");
  CHECK(shortest(std::nextafter(1.0, 0.0)) == "0.9999999999999999");
  // 17-digit ones from a seeded draw of bit patterns, until a few thousand are found
  std::mt19937_64 rng(rig::test::seed());
  std::uniform_int_distribution<std::uint64_t> bits;
  std::size_t found = 0;
  const std::size_t wanted = rig::test::cases(5000);
  for (std::size_t i = 0; found < wanted && i < 100 * wanted; ++i) {
    const double v = from_bits(bits(rng) >> 1);
    if (!std::isfinite(v) || v == 0.0 || significant_digits(v) != 17) continue;
    ++found;
    m.check(v);
  }
  CHECK(found == wanted);
  CHECK(m.count == 0);
}

TEST_CASE("shortest number text: subnormals") {
  Mismatches m;
  // the least ones, one by one (1, 2, 3 times denorm_min: "5e-324", "1e-323", "1.5e-323", ...)
  const std::uint64_t least = rig::test::cases(20000);
  for (std::uint64_t f = 1; f <= least; ++f) m.check(from_bits(f));
  // the greatest ones, just below DBL_MIN, and random ones
  for (std::uint64_t f = 0; f < 1000; ++f) m.check(from_bits(fraction_mask - f));
  std::mt19937_64 rng(rig::test::seed() + 1);
  std::uniform_int_distribution<std::uint64_t> fraction(1, fraction_mask);
  const std::size_t n = rig::test::cases(50000);
  for (std::size_t i = 0; i < n; ++i) m.check(from_bits(fraction(rng)));
  // every width of the significand: 2^j denorm_min and its neighbours
  for (int j = 0; j < 52; ++j) {
    const std::uint64_t f = std::uint64_t{1} << j;
    m.check(from_bits(f));
    m.check(from_bits(f + 1));
    if (f > 1) m.check(from_bits(f - 1));
  }
  CHECK(m.count == 0);
}

TEST_CASE("shortest number text: powers of two and their neighbours") {
  // at the bottom of a binade the gap to the lower neighbour is half the gap above: the one case
  // where the rounding interval is not centred on the value
  Mismatches m;
  for (std::uint64_t e = 1; e < 2047; ++e) {
    const std::uint64_t b = e << 52; // 2^(e - 1023)
    m.check(from_bits(b));
    m.check(from_bits(b + 1));
    m.check(from_bits(b - 1)); // the top of the binade below (the greatest subnormal for e = 1)
    m.check(from_bits(b + 2));
  }
  CHECK(m.count == 0);
}

TEST_CASE("shortest number text: ties between two candidates as short and as near") {
  // c / 4 with c odd in [2^52, 2^53): x.25 and x.75 in [2^50, 2^51), where 10 v is exactly halfway
  // between two 17-digit integers and both read back to v; the even one is fmt's
  Mismatches m;
  std::mt19937_64 rng(rig::test::seed() + 2);
  std::uniform_int_distribution<std::uint64_t> c(std::uint64_t{1} << 51, (std::uint64_t{1} << 52) - 1);
  const std::size_t n = rig::test::cases(20000);
  for (std::size_t i = 0; i < n; ++i) m.check(static_cast<double>(2 * c(rng) + 1) / 4);
  CHECK(shortest(1125899906842624.25) == "1125899906842624.2");
  CHECK(shortest(1125899906842624.75) == "1125899906842624.8");
  CHECK(m.count == 0);
}

TEST_CASE("shortest number text: a seeded sweep of random bit patterns over every exponent") {
  // every binary exponent (so every entry of the powers-of-ten table), random significands
  Mismatches m;
  std::mt19937_64 rng(rig::test::seed() + 3);
  std::uniform_int_distribution<std::uint64_t> fraction(0, fraction_mask);
  const std::size_t per_exponent = rig::test::cases(200);
  for (std::uint64_t e = 0; e < 2047; ++e) {
    for (std::size_t i = 0; i < per_exponent; ++i) {
      const double v = from_bits(e << 52 | fraction(rng));
      if (v != 0.0) m.check(v);
    }
  }
  CHECK(m.checked >= 2 * 2047 * per_exponent - 2);
  CHECK(m.count == 0);
}
