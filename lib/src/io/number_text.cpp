// Shortest round-trip text of a double, fast. The digits are the shortest that read back to the
// same double, the nearest to it where several are as short (shortest_digits.cpp, Schubfach: the
// digits fmt's Dragonbox gives fmt::format("{}")); the layout follows fmt's general format: fixed
// notation for decimal exponents in [-4, 16), else d.ddde+XX. Whole numbers (flags, counts, most
// of a table's integers) skip the digit search. Digits are written eight at a time with 32-bit
// arithmetic and a two-digit table, and there is no format-spec machinery to consult.
// tests/unit/io/number_text_test.cpp holds it to fmt::format("{}") on millions of values.
#include "rig/io/number_text.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "shortest_digits.hpp"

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
  // whole numbers (flags, counts, most of a table's integers) without the digit search
  if (value < 1e15 && value == std::trunc(value)) {
    const auto n = static_cast<std::uint64_t>(value);
    const int size = count_digits(n);
    write_digits(out, n, size);
    return out + size;
  }
  const Decimal dec = shortest_decimal(value);
  const std::uint64_t significand = dec.significand;
  const int size = count_digits(significand);
  const int exp10 = dec.exponent + size - 1; // of the first digit
  // the digits go straight where they belong (small fixed moves instead of copies)
  if (exp10 < -4 || exp10 >= 16) {
    // d[.ddd]e+XX, at least two exponent digits: the digits at out + 1, the first moved ahead of the point
    write_digits(out + 1, significand, size);
    out[0] = out[1];
    if (size > 1) {
      out[1] = '.';
      out += size + 1;
    } else {
      out += 1;
    }
    *out++ = 'e';
    int e = exp10;
    *out++ = e < 0 ? '-' : '+';
    if (e < 0) e = -e;
    if (e >= 100) {
      *out++ = static_cast<char>('0' + e / 100);
      e %= 100;
    }
    write2(out, static_cast<std::uint32_t>(e));
    return out + 2;
  }
  if (dec.exponent >= 0) {
    // 1234e12 -> 1234000000000000
    write_digits(out, significand, size);
    out += size;
    for (int i = 0; i < dec.exponent; ++i) *out++ = '0';
    return out;
  }
  if (exp10 >= 0) {
    // 1234e-2 -> 12.34: the digits at out + 1, the whole part moved ahead of the point
    write_digits(out + 1, significand, size);
    const int whole = exp10 + 1;
    for (int i = 0; i < whole; ++i) out[i] = out[i + 1];
    out[whole] = '.';
    return out + size + 1;
  }
  // 1234e-6 -> 0.001234 (at most four zeros after the point)
  *out++ = '0';
  *out++ = '.';
  for (int i = 0; i < -exp10 - 1; ++i) *out++ = '0';
  write_digits(out, significand, size);
  return out + size;
}

} // namespace rig::io
