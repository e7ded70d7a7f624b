// The bus frame decoder (rigfw/frame_decoder.hpp) on any byte stream, a byte at a time and a
// buffer at a time, and lib's stream decoder (rig/bus/frame_codec.hpp) in pieces whose sizes the
// first input byte sets.
// Invariants: both firmware paths give the same status after every 0x00 and the same frames; each
// block between two 0x00 is judged as cobs_decode and parse_frame judge it on their own; a good
// frame re-encodes (encode_frame) to exactly the bytes it came from; the counters add up to the
// blocks judged; lib's decoder hands out the same frames.
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "fuzz_check.hpp"
#include "rig/bus/frame_codec.hpp"
#include "rigfw/cobs.hpp"
#include "rigfw/frame.hpp"
#include "rigfw/frame_decoder.hpp"

namespace {

using rigfw::FrameDecoder;
using rigfw::FrameStatus;

bool same_header(const rigfw::FrameHeader& a, const rigfw::FrameHeader& b) {
  return a.version == b.version && a.flags == b.flags && a.session == b.session && a.seq == b.seq && a.dst == b.dst &&
         a.src == b.src && a.msg_id == b.msg_id && a.len == b.len;
}

// what a block (the bytes between two 0x00) must decode to, judged by the functions on their own
FrameStatus expected_status(const std::uint8_t* block, std::size_t n, bool& unsure) {
  unsure = false;
  std::vector<std::uint8_t> raw(n + 1);
  const long m = rigfw::cobs_decode(block, n, raw.data(), raw.size());
  if (m < 0) {
    // not a COBS block: cut short, or too long before the cut was seen
    unsure = true;
    return FrameStatus::bad_stuffing;
  }
  if (static_cast<std::size_t>(m) > rigfw::max_frame_bytes) return FrameStatus::too_long;
  rigfw::FrameHeader h;
  return rigfw::parse_frame(raw.data(), static_cast<std::size_t>(m), h);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t n) {
  if (n == 0) return 0;
  const std::size_t piece = 1 + data[0] % 64; // lib's decoder takes the stream in pieces of this size
  const std::uint8_t* wire = data + 1;
  const std::size_t size = n - 1;

  FrameDecoder by_byte, by_buffer;
  std::vector<rig::bus::Frame> frames;
  std::size_t block_start = 0, blocks = 0, at = 0;
  while (at < size) {
    // a buffer at a time: up to and including the next 0x00
    FrameStatus buffered = FrameDecoder::pending;
    const std::size_t took = by_buffer.push(wire + at, size - at, buffered);
    FUZZ_CHECK(took >= 1 && took <= size - at);
    FrameStatus s = FrameDecoder::pending;
    for (std::size_t k = 0; k < took; ++k) s = by_byte.push(wire[at + k]);
    FUZZ_CHECK(s == buffered);
    at += took;
    if (wire[at - 1] != rigfw::frame_delimiter) {
      FUZZ_CHECK(at == size && s == FrameDecoder::pending);
      break;
    }
    // the block just ended by the 0x00
    const std::uint8_t* block = wire + block_start;
    const std::size_t block_bytes = at - 1 - block_start;
    block_start = at;
    if (block_bytes == 0) {
      FUZZ_CHECK(s == FrameDecoder::pending);
      continue;
    }
    ++blocks;
    bool unsure = false;
    const FrameStatus want = expected_status(block, block_bytes, unsure);
    if (unsure) FUZZ_CHECK(s == FrameStatus::bad_stuffing || s == FrameStatus::too_long);
    else FUZZ_CHECK(s == want);
    if (s != FrameStatus::ok) continue;
    // a good frame: the same header both ways, and it re-encodes to the bytes it came from
    FUZZ_CHECK(same_header(by_byte.header(), by_buffer.header()));
    FUZZ_CHECK(std::memcmp(by_byte.payload(), by_buffer.payload(), by_byte.header().len) == 0);
    std::uint8_t again[rigfw::max_wire_bytes];
    const std::size_t w = rigfw::encode_frame(by_byte.header(), by_byte.payload(), again);
    FUZZ_CHECK(w == block_bytes + 1 && std::memcmp(again, block, w) == 0);
    frames.push_back({by_byte.header(), std::vector<std::uint8_t>(by_byte.payload(), by_byte.payload() + by_byte.header().len)});
  }
  const rigfw::FrameCounters& c = by_byte.counters();
  FUZZ_CHECK(c.frames == frames.size());
  FUZZ_CHECK(c.frames + c.bad_stuffing + c.bad_size + c.bad_crc + c.bad_header == blocks);
  FUZZ_CHECK(std::memcmp(&c, &by_buffer.counters(), sizeof c) == 0);

  // lib's decoder, in pieces: the same frames, in order
  rig::bus::StreamDecoder lib;
  std::vector<rig::bus::Frame> from_lib;
  for (std::size_t p = 0; p < size; p += piece) {
    const auto got = lib.feed(std::span<const std::uint8_t>(wire + p, std::min(piece, size - p)));
    from_lib.insert(from_lib.end(), got.begin(), got.end());
  }
  FUZZ_CHECK(from_lib.size() == frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i)
    FUZZ_CHECK(same_header(from_lib[i].header, frames[i].header) && from_lib[i].payload == frames[i].payload);
  // and lib's encoder writes each frame as the firmware does
  for (const auto& f : frames) {
    std::uint8_t fw[rigfw::max_wire_bytes];
    const std::size_t w = rigfw::encode_frame(f.header, f.payload.data(), fw);
    const std::vector<std::uint8_t> bytes = rig::bus::encode(f);
    FUZZ_CHECK(bytes.size() == w && std::memcmp(bytes.data(), fw, w) == 0);
  }
  return 0;
}
