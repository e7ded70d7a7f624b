#pragma once
// CRC-32C (Castagnoli; RFC 3720 appendix B.4): polynomial 0x1EDC6F41, reflected (0x82F63B78),
// init 0xFFFFFFFF, xorout 0xFFFFFFFF, check value 0xE3069283 for "123456789". It guards every bus
// frame (rigfw/frame.hpp): at the frames' lengths (at most 2032 bits) its Hamming distance is 6
// (Koopman, "32-Bit Cyclic Redundancy Codes for Internet Applications", DSN 2002), so every error
// of up to 5 bits is caught, and as any 32-bit CRC it catches every burst of up to 32 bits.
// Table-driven, "slicing by 8" (eight bytes per step through eight tables, 8 KiB of flash): the
// tables are computed by the compiler from the polynomial, not pasted.
#include <stddef.h>
#include <stdint.h>

namespace rigfw {

inline constexpr uint32_t crc32c_polynomial_reflected = 0x82F63B78u;
inline constexpr uint32_t crc32c_init = 0xFFFFFFFFu;
inline constexpr uint32_t crc32c_xorout = 0xFFFFFFFFu;

//! table[k][b]: the CRC register after byte b followed by k zero bytes (k = 0: the plain table).
struct Crc32cTables {
  uint32_t table[8][256];
};

namespace detail {
constexpr Crc32cTables make_crc32c_tables() {
  Crc32cTables t{};
  // one byte, bit by bit: the definition of the reflected CRC
  for (uint32_t b = 0; b < 256; ++b) {
    uint32_t r = b;
    for (int k = 0; k < 8; ++k) r = (r >> 1) ^ (crc32c_polynomial_reflected & (0u - (r & 1u)));
    t.table[0][b] = r;
  }
  // each further table: one more zero byte shifted through
  for (int k = 1; k < 8; ++k)
    for (uint32_t b = 0; b < 256; ++b) {
      const uint32_t prev = t.table[k - 1][b];
      t.table[k][b] = (prev >> 8) ^ t.table[0][prev & 0xFFu];
    }
  return t;
}
} // namespace detail

inline constexpr Crc32cTables crc32c_tables = detail::make_crc32c_tables();

#if defined(__x86_64__) && defined(__GNUC__)
namespace detail {
// On a host x86-64 processor with SSE 4.2 (every one since 2008), its crc32 instruction computes
// this very CRC (Castagnoli, reflected) eight bytes an instruction; the tables stay the definition
// and the boards' way, and the compiler's (constexpr) one.
__attribute__((target("sse4.2"))) inline uint32_t crc32c_update_sse42(uint32_t reg, const uint8_t* data, size_t n) {
  uint64_t r = reg;
  for (; n >= 8; n -= 8, data += 8) {
    uint64_t word;
    __builtin_memcpy(&word, data, 8);
    r = __builtin_ia32_crc32di(r, word);
  }
  uint32_t r32 = static_cast<uint32_t>(r);
  for (; n > 0; --n, ++data) r32 = __builtin_ia32_crc32qi(r32, *data);
  return r32;
}
inline const bool crc32c_has_sse42 = [] {
  __builtin_cpu_init(); // this may run before libgcc's own initializer
  return __builtin_cpu_supports("sse4.2") != 0;
}();
} // namespace detail
#endif

//! Runs `n` bytes through the CRC register `reg` (no init, no xorout) by the tables.
constexpr uint32_t crc32c_update_tables(uint32_t reg, const uint8_t* data, size_t n) {
  const auto& t = crc32c_tables.table;
  // eight bytes at a time, read byte by byte (no alignment needed)
  for (; n >= 8; n -= 8, data += 8) {
    const uint32_t lo = reg ^ (static_cast<uint32_t>(data[0]) | static_cast<uint32_t>(data[1]) << 8 |
                               static_cast<uint32_t>(data[2]) << 16 | static_cast<uint32_t>(data[3]) << 24);
    reg = t[7][lo & 0xFFu] ^ t[6][(lo >> 8) & 0xFFu] ^ t[5][(lo >> 16) & 0xFFu] ^ t[4][lo >> 24] ^ t[3][data[4]] ^
          t[2][data[5]] ^ t[1][data[6]] ^ t[0][data[7]];
  }
  // the rest one byte at a time
  for (; n > 0; --n, ++data) reg = (reg >> 8) ^ t[0][(reg ^ *data) & 0xFFu];
  return reg;
}

//! Runs `n` bytes through the CRC register `reg` (no init, no xorout): chain calls over pieces.
constexpr uint32_t crc32c_update(uint32_t reg, const uint8_t* data, size_t n) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (!__builtin_is_constant_evaluated() && detail::crc32c_has_sse42) return detail::crc32c_update_sse42(reg, data, n);
#endif
  return crc32c_update_tables(reg, data, n);
}

//! The CRC-32C of `n` bytes.
constexpr uint32_t crc32c(const uint8_t* data, size_t n) { return crc32c_update(crc32c_init, data, n) ^ crc32c_xorout; }

namespace detail {
constexpr uint8_t crc32c_check_input[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
static_assert(crc32c(crc32c_check_input, 9) == 0xE3069283u, "CRC-32C check value (RFC 3720, B.4)");
} // namespace detail

} // namespace rigfw
