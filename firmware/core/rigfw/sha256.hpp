#pragma once
// SHA-256 (FIPS 180-4, "Secure Hash Standard", sections 4.1.2, 4.2.2, 5.1.1, 5.3.3 and 6.2):
// the digest of an OTA image's payload, computed by the board over its flash and by the host
// when it packs the image. Streaming, fixed storage (a 64-byte block and eight words), no heap.
#include <stddef.h>
#include <stdint.h>

namespace rigfw {

constexpr uint32_t sha256_digest_bytes = 32;

class Sha256 {
 public:
  Sha256() { reset(); }

  //! Starts a new message (the initial hash value of section 5.3.3).
  void reset() {
    constexpr uint32_t h0[8] = {0x6a09e667u, 0xbb67ae85u, 0x3c6ef372u, 0xa54ff53au,
                                0x510e527fu, 0x9b05688cu, 0x1f83d9abu, 0x5be0cd19u};
    for (int k = 0; k < 8; ++k) h_[k] = h0[k];
    used_ = 0;
    length_bytes_ = 0;
  }

  //! Adds `n` bytes of the message.
  void update(const uint8_t* data, size_t n) {
    length_bytes_ += n;
    // the block begun by an earlier call, then whole blocks straight from the message (no copy),
    // then the rest into the block
    while (used_ > 0 && n > 0) {
      block_[used_++] = *data++;
      --n;
      if (used_ == 64) {
        compress(block_);
        used_ = 0;
      }
    }
    for (; n >= 64; data += 64, n -= 64) compress(data);
    // (used_ is 0 here; its bound spelled out for the compiler's loop analysis)
    for (; n > 0 && used_ < 64; --n) block_[used_++] = *data++;
  }

  //! Pads the message (section 5.1.1: a 1 bit, zeros, the length in bits as 64 bits big-endian)
  //! and writes the digest, big-endian words (section 6.2.2, step 4). Call reset() to reuse.
  void finish(uint8_t digest[sha256_digest_bytes]) {
    const uint64_t length_bits = length_bytes_ * 8u;
    block_[used_++] = 0x80u;
    if (used_ > 56) {
      while (used_ < 64) block_[used_++] = 0;
      compress(block_);
      used_ = 0;
    }
    while (used_ < 56) block_[used_++] = 0;
    for (int k = 0; k < 8; ++k) block_[56 + k] = static_cast<uint8_t>(length_bits >> (56 - 8 * k));
    compress(block_);
    used_ = 0;
    for (int k = 0; k < 8; ++k)
      for (int b = 0; b < 4; ++b) digest[4 * k + b] = static_cast<uint8_t>(h_[k] >> (24 - 8 * b));
  }

 private:
  static constexpr uint32_t rotr(uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

  // one block through the compression function (section 6.2.2, steps 1-4)
  void compress(const uint8_t* block) {
    // the constants K of section 4.2.2
    static constexpr uint32_t K[64] = {
        0x428a2f98u, 0x71374491u, 0xb5c0fbcfu, 0xe9b5dba5u, 0x3956c25bu, 0x59f111f1u, 0x923f82a4u, 0xab1c5ed5u,
        0xd807aa98u, 0x12835b01u, 0x243185beu, 0x550c7dc3u, 0x72be5d74u, 0x80deb1feu, 0x9bdc06a7u, 0xc19bf174u,
        0xe49b69c1u, 0xefbe4786u, 0x0fc19dc6u, 0x240ca1ccu, 0x2de92c6fu, 0x4a7484aau, 0x5cb0a9dcu, 0x76f988dau,
        0x983e5152u, 0xa831c66du, 0xb00327c8u, 0xbf597fc7u, 0xc6e00bf3u, 0xd5a79147u, 0x06ca6351u, 0x14292967u,
        0x27b70a85u, 0x2e1b2138u, 0x4d2c6dfcu, 0x53380d13u, 0x650a7354u, 0x766a0abbu, 0x81c2c92eu, 0x92722c85u,
        0xa2bfe8a1u, 0xa81a664bu, 0xc24b8b70u, 0xc76c51a3u, 0xd192e819u, 0xd6990624u, 0xf40e3585u, 0x106aa070u,
        0x19a4c116u, 0x1e376c08u, 0x2748774cu, 0x34b0bcb5u, 0x391c0cb3u, 0x4ed8aa4au, 0x5b9cca4fu, 0x682e6ff3u,
        0x748f82eeu, 0x78a5636fu, 0x84c87814u, 0x8cc70208u, 0x90befffau, 0xa4506cebu, 0xbef9a3f7u, 0xc67178f2u};
    // the message schedule W, kept as a 16-word ring (step 1)
    uint32_t w[16];
    for (int t = 0; t < 16; ++t)
      w[t] = (uint32_t(block[4 * t]) << 24) | (uint32_t(block[4 * t + 1]) << 16) | (uint32_t(block[4 * t + 2]) << 8) |
             uint32_t(block[4 * t + 3]);
    uint32_t a = h_[0], b = h_[1], c = h_[2], d = h_[3], e = h_[4], f = h_[5], g = h_[6], h = h_[7];
    for (int t = 0; t < 64; ++t) {
      if (t >= 16) {
        const uint32_t w15 = w[(t - 15) & 15], w2 = w[(t - 2) & 15];
        const uint32_t s0 = rotr(w15, 7) ^ rotr(w15, 18) ^ (w15 >> 3);  // sigma0, (4.6)
        const uint32_t s1 = rotr(w2, 17) ^ rotr(w2, 19) ^ (w2 >> 10);   // sigma1, (4.7)
        w[t & 15] = w[t & 15] + s0 + w[(t - 7) & 15] + s1;
      }
      // steps 3: Sigma1 (4.5), Ch (4.2), Sigma0 (4.4), Maj (4.3)
      const uint32_t t1 = h + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + K[t] + w[t & 15];
      const uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
      h = g;
      g = f;
      f = e;
      e = d + t1;
      d = c;
      c = b;
      b = a;
      a = t1 + t2;
    }
    h_[0] += a;
    h_[1] += b;
    h_[2] += c;
    h_[3] += d;
    h_[4] += e;
    h_[5] += f;
    h_[6] += g;
    h_[7] += h;
  }

  uint32_t h_[8];
  uint8_t block_[64];
  size_t used_;
  uint64_t length_bytes_;
};

} // namespace rigfw
