// COBS (rigfw/cobs.hpp) on any bytes: the input is encoded and decoded back, and decoded as a
// block of its own.
// Invariants: encode writes no 0x00 and at most cobs_max_encoded(n) bytes, decode(encode(x)) == x
// and needs exactly n bytes of room; a block that decodes is the one encode writes for what it
// decodes to (COBS is canonical once an empty last group after a full one is refused).
#include <cstdint>
#include <cstring>
#include <vector>

#include "fuzz_check.hpp"
#include "rigfw/cobs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t n) {
  // encode, then decode back
  std::vector<std::uint8_t> encoded(rigfw::cobs_max_encoded(n));
  const std::size_t w = rigfw::cobs_encode(data, n, encoded.data());
  FUZZ_CHECK(w >= 1 && w <= encoded.size());
  FUZZ_CHECK(std::memchr(encoded.data(), 0, w) == nullptr);
  std::vector<std::uint8_t> decoded(n + 1);
  FUZZ_CHECK(rigfw::cobs_decode(encoded.data(), w, decoded.data(), n) == static_cast<long>(n));
  FUZZ_CHECK(n == 0 || std::memcmp(decoded.data(), data, n) == 0);
  if (n > 0) FUZZ_CHECK(rigfw::cobs_decode(encoded.data(), w, decoded.data(), n - 1) == -1);

  // the input as an encoded block: what decodes re-encodes to the same bytes (the empty block,
  // which decodes to nothing, is the one exception: encode writes "01" for nothing)
  std::vector<std::uint8_t> block(n + 1);
  const long m = rigfw::cobs_decode(data, n, block.data(), block.size());
  if (m >= 0 && n > 0) {
    FUZZ_CHECK(static_cast<std::size_t>(m) <= n);
    std::vector<std::uint8_t> again(rigfw::cobs_max_encoded(static_cast<std::size_t>(m)));
    const std::size_t k = rigfw::cobs_encode(block.data(), static_cast<std::size_t>(m), again.data());
    FUZZ_CHECK(k == n && std::memcmp(again.data(), data, n) == 0);
  }
  return 0;
}
