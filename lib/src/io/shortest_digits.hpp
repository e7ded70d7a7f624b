#pragma once
// The shortest decimal that reads back to a double, by Schubfach (shortest_digits.cpp).
#include <cstdint>

namespace rig::io {

//! significand * 10^exponent, the significand without trailing zeros
struct Decimal {
  std::uint64_t significand;
  int exponent;
};

//! For a finite v > 0: the decimal with the fewest significant digits that rounds (to nearest,
//! ties to even) back to v; of several such, the one nearest to v, and of two as near, the one
//! with an even last digit. These are the digits fmt::format("{}") (Dragonbox), Ryu and
//! std::to_chars give.
Decimal shortest_decimal(double v) noexcept;

} // namespace rig::io
