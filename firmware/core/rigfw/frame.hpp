#pragma once
// A bus frame: the unit host and boards exchange (doc/design.md, Wire schema). Before stuffing,
// little-endian, each field written on its own (no struct is copied to the wire):
//   offset 0 version:u8 | 1 flags:u8 | 2 session:u16 | 4 seq:u16 | 6 dst:u8 | 7 src:u8 |
//   8 msg_id:u8 | 9 len:u8 | 10 payload (len <= 240 bytes) | 10+len crc:u32
// crc is the CRC-32C (rigfw/crc32c.hpp) of bytes 0 through 9+len. On the wire the frame is
// COBS-stuffed (rigfw/cobs.hpp) and ended by one 0x00: at most 254 bytes stuff to at most 255,
// so a frame takes at most 256 bytes of wire.
// An address byte is bus << 4 | node (rigfw/bus_address.hpp).
#include <stddef.h>
#include <stdint.h>

#include "rigfw/cobs.hpp"
#include "rigfw/crc32c.hpp"

namespace rigfw {

inline constexpr uint8_t wire_version = 1;              //!< the frame layout above
inline constexpr size_t frame_header_bytes = 10;
inline constexpr size_t frame_crc_bytes = 4;
inline constexpr size_t max_payload_bytes = 240;
inline constexpr size_t max_frame_bytes = frame_header_bytes + max_payload_bytes + frame_crc_bytes; //!< 254, before stuffing
inline constexpr size_t max_wire_bytes = cobs_max_encoded(max_frame_bytes) + 1;                     //!< 256, with the delimiter
inline constexpr uint8_t frame_delimiter = 0x00;

//! flags: bits with fixed meanings; the others are sent as 0 and a frame with one set is refused.
inline constexpr uint8_t flag_ack_wanted = 0x01; //!< the receiver answers with ACK or NACK
inline constexpr uint8_t flag_retry = 0x02;      //!< a repeat of a frame sent before (same session and seq)
inline constexpr uint8_t flag_unasked = 0x04;    //!< sent of the sender's own accord (telemetry): it answers no request
inline constexpr uint8_t flags_known = flag_ack_wanted | flag_retry | flag_unasked;

//! The header of a frame, as decoded.
struct FrameHeader {
  uint8_t version = wire_version;
  uint8_t flags = 0;
  uint16_t session = 0; //!< the sender's session, fresh at each start (sent in its HELLO)
  uint16_t seq = 0;     //!< the sender's frame count in its session, wrapping; an answer's: the request's
  uint8_t dst = 0;      //!< address of the receiver
  uint8_t src = 0;      //!< address of the sender
  uint8_t msg_id = 0;   //!< rigfw/message_ids.hpp
  uint8_t len = 0;      //!< payload bytes
};

//! Why a block of bytes is not a frame; the numbers are stable (counted and reported).
enum class FrameStatus : uint8_t {
  ok = 0,
  bad_stuffing = 1, //!< not a valid COBS block (a group runs past the delimiter)
  too_short = 2,    //!< fewer bytes than a header and a crc
  too_long = 3,     //!< more bytes than the largest frame
  bad_length = 4,   //!< len disagrees with the bytes received, or exceeds 240
  bad_crc = 5,      //!< the crc does not match
  bad_version = 6,  //!< an intact frame of another wire version
  bad_flags = 7,    //!< an intact frame with a flag bit this version does not know
};

namespace detail {
constexpr void put_u16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}
constexpr void put_u32(uint8_t* p, uint32_t v) {
  for (int k = 0; k < 4; ++k) p[k] = static_cast<uint8_t>(v >> (8 * k));
}
constexpr uint16_t get_u16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | p[1] << 8); }
constexpr uint32_t get_u32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 | static_cast<uint32_t>(p[2]) << 16 |
         static_cast<uint32_t>(p[3]) << 24;
}
} // namespace detail

//! Writes the unstuffed frame of `h` (h.len taken as the payload length) into `out` (room for
//! max_frame_bytes); returns its length, or 0 when h.len exceeds 240.
constexpr size_t put_frame(const FrameHeader& h, const uint8_t* payload, uint8_t* out) {
  if (h.len > max_payload_bytes) return 0;
  out[0] = h.version;
  out[1] = h.flags;
  detail::put_u16(out + 2, h.session);
  detail::put_u16(out + 4, h.seq);
  out[6] = h.dst;
  out[7] = h.src;
  out[8] = h.msg_id;
  out[9] = h.len;
  for (size_t k = 0; k < h.len; ++k) out[frame_header_bytes + k] = payload[k];
  const size_t body = frame_header_bytes + h.len;
  detail::put_u32(out + body, crc32c(out, body));
  return body + frame_crc_bytes;
}

//! Checks the unstuffed frame of `n` bytes and decodes its header into `h`; on ok the payload is
//! the h.len bytes at raw + frame_header_bytes. The header is decoded also for bad_version and
//! bad_flags (the frame is intact: it may be answered).
constexpr FrameStatus parse_frame(const uint8_t* raw, size_t n, FrameHeader& h) {
  if (n < frame_header_bytes + frame_crc_bytes) return FrameStatus::too_short;
  if (n > max_frame_bytes) return FrameStatus::too_long;
  const size_t body = n - frame_crc_bytes;
  if (raw[9] != body - frame_header_bytes) return FrameStatus::bad_length;
  if (crc32c(raw, body) != detail::get_u32(raw + body)) return FrameStatus::bad_crc;
  h.version = raw[0];
  h.flags = raw[1];
  h.session = detail::get_u16(raw + 2);
  h.seq = detail::get_u16(raw + 4);
  h.dst = raw[6];
  h.src = raw[7];
  h.msg_id = raw[8];
  h.len = raw[9];
  if (h.version != wire_version) return FrameStatus::bad_version;
  if ((h.flags & ~flags_known) != 0) return FrameStatus::bad_flags;
  return FrameStatus::ok;
}

//! Writes the frame as it goes on the wire, stuffed and ended by 0x00, into `out` (room for
//! max_wire_bytes); returns the bytes written, or 0 when h.len exceeds 240.
constexpr size_t encode_frame(const FrameHeader& h, const uint8_t* payload, uint8_t* out) {
  uint8_t raw[max_frame_bytes]; // every byte read is written first
  const size_t n = put_frame(h, payload, raw);
  if (n == 0) return 0;
  const size_t w = cobs_encode(raw, n, out);
  out[w] = frame_delimiter;
  return w + 1;
}

} // namespace rigfw
