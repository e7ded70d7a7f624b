// Shortest round-trip text of a double, fast. Whole numbers (flags, counts, most of a table's
// integers) are written here, eight digits at a time with 32-bit arithmetic and a two-digit
// table; every other number goes through fmt's compiled "{}" (fmt/compile.h, public), so its
// text is fmt::format("{}")'s by construction. std::to_chars gives the same digits but is slower
// (GCC 12: bench-csv-cat of bench/csv-io.sh took about a third longer with it; with the
// compiled format it is within the run-to-run spread of the former direct Dragonbox call).
// tests/unit/io/number_text_test.cpp holds it to fmt::format("{}") on millions of values.
#include "rig/io/number_text.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

#include <fmt/compile.h>

namespace rig::io {

namespace {

constexpr char digit_pairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

inline void write2(char* p, std::uint32_t n) { std::memcpy(p, digit_pairs + 2 * n, 2); }

// n < 10^8 as exactly eight digits
inline void write8(char* p, std::uint32_t n) {
  const std::uint32_t hi = n / 10000, lo = n % 10000;
  write2(p, hi / 100);
  write2(p + 2, hi % 100);
  write2(p + 4, lo / 100);
  write2(p + 6, lo % 100);
}

int count_digits(std::uint64_t n) {
  int d = 1;
  for (;;) {
    if (n < 10) return d;
    if (n < 100) return d + 1;
    if (n < 1000) return d + 2;
    if (n < 10000) return d + 3;
    n /= 10000;
    d += 4;
  }
}

// the `size` digits of n, ending at p + size
void write_digits(char* p, std::uint64_t n, int size) {
  char* end = p + size;
  while (n >= 100000000) {
    end -= 8;
    write8(end, static_cast<std::uint32_t>(n % 100000000));
    n /= 100000000;
  }
  auto m = static_cast<std::uint32_t>(n);
  while (m >= 100) {
    end -= 2;
    write2(end, m % 100);
    m /= 100;
  }
  if (m >= 10) {
    end -= 2;
    write2(end, m);
  } else {
    *--end = static_cast<char>('0' + m);
  }
}

} // namespace

char* write_shortest(char* out, double value) noexcept {
  if (value == 0.0) {
    *out = '0'; // and -0 too
    return out + 1;
  }
  if (!std::isfinite(value)) {
    const char* text = std::isnan(value) ? "nan" : value > 0 ? "inf" : "-inf";
    const std::size_t n = std::strlen(text);
    std::memcpy(out, text, n);
    return out + n;
  }
  if (value < 0) {
    *out++ = '-';
    value = -value;
  }
  // whole numbers (flags, counts, most of a table's integers) without the general path
  if (value < 1e15 && value == std::trunc(value)) {
    const auto n = static_cast<std::uint64_t>(value);
    const int size = count_digits(n);
    write_digits(out, n, size);
    return out + size;
  }
  // the rest through fmt's compiled "{}": its shortest round-trip digits in its general layout,
  // by the public API (the format string is parsed at compile time)
  return fmt::format_to(out, FMT_COMPILE("{}"), value);
}

} // namespace rig::io
