#pragma once
// Consistent Overhead Byte Stuffing (Cheshire and Baker, "Consistent Overhead Byte Stuffing",
// IEEE/ACM Transactions on Networking, 1999): a block of bytes rewritten without any 0x00, so
// 0x00 can end every frame on the wire and a receiver finds the next frame after any error.
// The encoded block is a run of groups, each a code byte c (1-255) followed by c - 1 data bytes;
// a group with c < 255 stands for its data and one 0x00, and the block's final 0x00 is implied.
// Overhead: one byte per 254 data bytes begun.
#include <stddef.h>
#include <stdint.h>

namespace rigfw {

//! The most bytes cobs_encode writes for `n` input bytes (the delimiter not counted): one code
//! byte per 254 data bytes begun, and one for an empty block.
constexpr size_t cobs_max_encoded(size_t n) { return n == 0 ? 1 : n + (n + 253) / 254; }

namespace detail {
//! Copies the bytes of `in` up to its first 0x00, at most `limit`, to `out`; returns how many. Eight
//! at a time while none of the eight is 0x00 (the test of a word for a zero byte: Mycroft's, as in
//! the "Bit Twiddling Hacks"), so the compiler loads and stores them as one word.
constexpr size_t copy_nonzero(const uint8_t* in, size_t limit, uint8_t* out) {
  size_t k = 0;
  for (; k + 8 <= limit; k += 8) {
    uint64_t v = 0;
    for (int b = 0; b < 8; ++b) v |= static_cast<uint64_t>(in[k + b]) << (8 * b);
    if (((v - 0x0101010101010101ull) & ~v & 0x8080808080808080ull) != 0) break;
    for (int b = 0; b < 8; ++b) out[k + b] = in[k + b];
  }
  for (; k < limit && in[k] != 0; ++k) out[k] = in[k];
  return k;
}
} // namespace detail

//! Encodes `n` bytes of `in` into `out` (room for cobs_max_encoded(n)); returns the bytes written.
//! The 0x00 delimiter is not written.
constexpr size_t cobs_encode(const uint8_t* in, size_t n, uint8_t* out) {
  size_t w = 0;
  size_t i = 0;
  for (;;) {
    // a group: the data bytes up to the next 0x00, the input's end or 254 of them, after its code
    const size_t limit = n - i < 254 ? n - i : 254;
    const size_t code_at = w++;
    const size_t run = detail::copy_nonzero(in + i, limit, out + w);
    out[code_at] = static_cast<uint8_t>(run + 1);
    w += run;
    i += run;
    // the end: after a group the input's end cut short, or a full one (which needs no further group)
    if (i == n) return w;
    // a 0x00 closes the group (a full group's next byte starts the next group)
    if (run < 254) ++i;
  }
}

//! Decodes one encoded block of `n` bytes (no delimiter) into `out` (room for `cap` bytes); returns
//! the decoded length, or -1 when the block holds a 0x00, a group runs past its end, it ends in
//! an empty group after a full one (which cobs_encode never writes), or the output would exceed `cap`.
constexpr long cobs_decode(const uint8_t* in, size_t n, uint8_t* out, size_t cap) {
  size_t r = 0;
  size_t w = 0;
  uint8_t previous = 0;
  while (r < n) {
    const uint8_t code = in[r++];
    if (code == 0 || r + code - 1 > n) return -1;
    if (code == 1 && previous == 0xFF && r == n) return -1;
    previous = code;
    for (uint8_t k = 1; k < code; ++k) {
      if (in[r] == 0 || w == cap) return -1;
      out[w++] = in[r++];
    }
    // the group's implied zero, unless it is the block's end or a full group
    if (code != 0xFF && r < n) {
      if (w == cap) return -1;
      out[w++] = 0;
    }
  }
  return static_cast<long>(w);
}

} // namespace rigfw
