// CRC-32C: the check value, the table-driven register and the host's crc32 instruction against the
// bit-by-bit definition, chaining. CI.
#include <doctest/doctest.h>

#include <random>
#include <vector>

#include "rigfw/crc32c.hpp"
#include "support/seed.hpp"

namespace {
// the definition, one bit at a time, shifting right (reflected)
uint32_t crc32c_bitwise(const std::vector<uint8_t>& d) {
  uint32_t r = 0xFFFFFFFFu;
  for (uint8_t b : d) {
    r ^= b;
    for (int k = 0; k < 8; ++k) r = (r & 1u) != 0 ? (r >> 1) ^ 0x82F63B78u : r >> 1;
  }
  return ~r;
}
} // namespace

TEST_CASE("crc32c: the check value of \"123456789\" is 0xE3069283") {
  const uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  CHECK(rigfw::crc32c(text, sizeof text) == 0xE3069283u);
  // RFC 3720 B.4: 32 bytes of zeros, and of 0xFF
  std::vector<uint8_t> zeros(32, 0), ones(32, 0xFF);
  CHECK(rigfw::crc32c(zeros.data(), 32) == 0x8A9136AAu);
  CHECK(rigfw::crc32c(ones.data(), 32) == 0x62A8AB43u);
}

TEST_CASE("crc32c: eight bytes a step gives the bit-by-bit register for every length, and chains") {
  std::mt19937_64 rng(rig::test::seed());
  for (size_t n = 0; n <= 300; ++n) {
    std::vector<uint8_t> d(n);
    for (auto& b : d) b = static_cast<uint8_t>(rng());
    const uint32_t whole = rigfw::crc32c(d.data(), n);
    REQUIRE(whole == crc32c_bitwise(d));
    // the tables (the boards' way) and, on a host with SSE 4.2, its crc32 instruction agree
    CHECK((rigfw::crc32c_update_tables(rigfw::crc32c_init, d.data(), n) ^ rigfw::crc32c_xorout) == whole);
    const size_t cut = n / 3;
    const uint32_t reg = rigfw::crc32c_update(rigfw::crc32c_init, d.data(), cut);
    CHECK((rigfw::crc32c_update(reg, d.data() + cut, n - cut) ^ rigfw::crc32c_xorout) == whole);
  }
}

#if defined(__x86_64__) && defined(__GNUC__)
TEST_CASE("crc32c: the host's crc32 instruction, where the processor has it, gives the bit-by-bit register") {
  if (!rigfw::detail::crc32c_has_sse42) {
    MESSAGE("crc32c: this processor has no SSE 4.2; the tables are used");
    return;
  }
  std::mt19937_64 rng(rig::test::seed());
  for (size_t n = 0; n <= 300; ++n) {
    std::vector<uint8_t> d(n);
    for (auto& b : d) b = static_cast<uint8_t>(rng());
    CHECK((rigfw::detail::crc32c_update_sse42(rigfw::crc32c_init, d.data(), n) ^ rigfw::crc32c_xorout) == crc32c_bitwise(d));
  }
}
#endif
