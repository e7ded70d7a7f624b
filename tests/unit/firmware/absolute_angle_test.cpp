// rigfw::absolute_angle_update: counts to a continuous angle across the encoder's wrap, offsets and
// direction, and random walks that must come back as the angle they were made from.
#include <cmath>
#include <cstdint>
#include <random>

#include <doctest/doctest.h>

#include "rigfw/absolute_angle.hpp"
#include "support/seed.hpp"

namespace {
constexpr double two_pi = 6.283185307179586;
constexpr std::uint32_t n14 = 16384; // AS5048: 14 bits
} // namespace

TEST_CASE("a 14-bit reading through 16383 -> 0 and back is one count, not a turn") {
  const rigfw::AbsoluteAngleConfig c;
  rigfw::AbsoluteAngleState s;
  CHECK(rigfw::absolute_angle_update<double>(c, s, 16382, n14) == doctest::Approx(-2 * two_pi / n14));
  CHECK(rigfw::absolute_angle_update<double>(c, s, 16383, n14) == doctest::Approx(-1 * two_pi / n14));
  CHECK(rigfw::absolute_angle_update<double>(c, s, 0, n14) == doctest::Approx(0.0).scale(1));
  CHECK(rigfw::absolute_angle_update<double>(c, s, 1, n14) == doctest::Approx(two_pi / n14));
  CHECK(rigfw::absolute_angle_update<double>(c, s, 16383, n14) == doctest::Approx(-two_pi / n14));
  // a whole turn forwards in steps under half a turn
  for (std::uint32_t k : {4000u, 8000u, 12000u, 16000u, 100u})
    (void)rigfw::absolute_angle_update<double>(c, s, k, n14);
  CHECK(s.turns == 1);
  CHECK(rigfw::absolute_angle_update<double>(c, s, 100, n14) == doctest::Approx(two_pi * (1.0 + 100.0 / n14)));
}

TEST_CASE("the first reading lies in (-pi, pi] about the zero offset; reversed counts fall") {
  rigfw::AbsoluteAngleConfig c;
  c.zero_counts = 16000;
  rigfw::AbsoluteAngleState s;
  // 200 counts past the offset, through the wrap
  CHECK(rigfw::absolute_angle_update<double>(c, s, 200 - (n14 - 16000), n14) == doctest::Approx(two_pi * 200 / n14));
  rigfw::AbsoluteAngleState s2;
  CHECK(rigfw::absolute_angle_update<double>(c, s2, 15000, n14) == doctest::Approx(-two_pi * 1000 / n14));
  c.reversed = true;
  rigfw::AbsoluteAngleState s3;
  CHECK(rigfw::absolute_angle_update<double>(c, s3, 15000, n14) == doctest::Approx(two_pi * 1000 / n14));
  // exactly half a turn away is +pi
  rigfw::AbsoluteAngleState s4;
  c.reversed = false;
  CHECK(rigfw::absolute_angle_update<double>(c, s4, 16000 - n14 / 2, n14) == doctest::Approx(two_pi / 2));
}

TEST_CASE("random walks of under half a turn per reading come back as the angle walked") {
  const auto seed = rig::test::seed();
  CAPTURE(seed);
  std::mt19937_64 rng(seed);
  for (std::size_t trial = 0; trial < rig::test::cases(50); ++trial) {
    const std::uint32_t n = trial % 2 == 0 ? n14 : 4096 + static_cast<std::uint32_t>(rng() % 5000);
    rigfw::AbsoluteAngleConfig c;
    c.zero_counts = static_cast<std::uint32_t>(rng() % n);
    c.reversed = rng() % 2 == 1;
    rigfw::AbsoluteAngleState s;
    std::uniform_int_distribution<std::int64_t> step(-static_cast<std::int64_t>(n / 2) + 1, static_cast<std::int64_t>(n / 2) - 1);
    std::int64_t at = static_cast<std::int64_t>(rng() % (n / 2)); // counts from the zero, first within half a turn
    for (int k = 0; k < 2000; ++k) {
      const std::int64_t raw = ((at + static_cast<std::int64_t>(c.zero_counts)) % n + n) % n;
      const double theta = rigfw::absolute_angle_update<double>(c, s, static_cast<std::uint32_t>(raw), n);
      const double want = (c.reversed ? -1.0 : 1.0) * two_pi * static_cast<double>(at) / n;
      REQUIRE(theta == doctest::Approx(want).epsilon(1e-12).scale(1));
      at += step(rng);
    }
  }
}
