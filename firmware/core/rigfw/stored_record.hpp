#pragma once
// A fixed-layout record kept in a board's flash (paper section 2.2: a joint's ID, encoder
// offsets and controller parameters). The image at `offset`, padded with 0xFF to whole write units:
//   magic (4 bytes) | layout (2) | size (2) | payload (size bytes) | crc (4)
// little-endian, crc the CRC-32 (IEEE 802.3, reflected 0xEDB88320) of everything before it. The
// crc is written last, so a write cut short by a power loss leaves a record that does not load.
#include <stddef.h>
#include <stdint.h>

#include <type_traits>

#include "righal/flash.hpp"

namespace rigfw {

//! What loading found; the numbers are stable (they cross the wire in replies).
enum class RecordStatus : uint8_t {
  ok = 0,
  empty = 1,        //!< erased flash: nothing was ever stored
  wrong_layout = 2, //!< a record of another layout or size (older firmware's)
  corrupt = 3,      //!< the crc does not match: a cut-short write or worn flash
  flash_error = 4,  //!< the flash refused the operation
};

constexpr uint32_t record_magic = 0x52464752u; //!< "RGFR" read as little-endian bytes
constexpr uint32_t record_header_bytes = 8;

namespace detail {
constexpr uint32_t crc32_update(uint32_t crc, uint8_t byte) {
  crc ^= byte;
  for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  return crc;
}
constexpr void put_le(uint8_t* p, uint32_t v, int bytes) {
  for (int k = 0; k < bytes; ++k) p[k] = static_cast<uint8_t>(v >> (8 * k));
}
constexpr uint32_t get_le(const uint8_t* p, int bytes) {
  uint32_t v = 0;
  for (int k = 0; k < bytes; ++k) v |= static_cast<uint32_t>(p[k]) << (8 * k);
  return v;
}
} // namespace detail

//! The bytes the record of a T takes in flash before padding.
template <class T>
constexpr uint32_t record_bytes() {
  return record_header_bytes + static_cast<uint32_t>(sizeof(T)) + 4u;
}

//! Erases the units the record needs at `offset` (a multiple of the erase unit) and writes `value`
//! of layout number `layout`.
template <class T>
righal::FlashResult store_record(righal::Flash& flash, uint32_t offset, uint16_t layout, const T& value) {
  static_assert(std::is_trivially_copyable_v<T>, "a record is stored as its bytes");
  static_assert(sizeof(T) <= 0xFFFFu, "a record's payload is at most 65535 bytes");
  const uint32_t unit = flash.write_unit();
  const uint32_t erase = flash.erase_unit();
  constexpr uint32_t chunk_max = 64;
  if (unit == 0 || unit > chunk_max || erase == 0 || offset % erase != 0) return righal::FlashResult::misaligned;
  const uint32_t total = record_bytes<T>();
  const uint32_t padded = (total + unit - 1) / unit * unit;
  if (offset > flash.size() || flash.size() - offset < padded) return righal::FlashResult::out_of_range;
  for (uint32_t at = 0; at < padded; at += erase) {
    const righal::FlashResult r = flash.erase(offset + at);
    if (r != righal::FlashResult::ok) return r;
  }
  // the image byte by byte, written a chunk of whole units at a time, the crc's unit last
  const auto byte_at = [&](uint32_t i, uint32_t crc) -> uint8_t {
    uint8_t header[record_header_bytes] = {};
    detail::put_le(header, record_magic, 4);
    detail::put_le(header + 4, layout, 2);
    detail::put_le(header + 6, static_cast<uint32_t>(sizeof(T)), 2);
    const uint8_t* payload = reinterpret_cast<const uint8_t*>(&value);
    if (i < record_header_bytes) return header[i];
    if (i < record_header_bytes + sizeof(T)) return payload[i - record_header_bytes];
    if (i < total) return static_cast<uint8_t>(crc >> (8 * (i - (total - 4u))));
    return 0xFFu;
  };
  uint32_t crc = 0xFFFFFFFFu;
  for (uint32_t i = 0; i < total - 4u; ++i) crc = detail::crc32_update(crc, byte_at(i, 0));
  crc = ~crc;
  const uint32_t chunk = chunk_max / unit * unit;
  const uint32_t crc_start = (total - 4u) / unit * unit; // the unit holding the crc's first byte
  uint8_t buf[chunk_max];
  const auto write_span = [&](uint32_t from, uint32_t to) {
    for (uint32_t at = from; at < to; at += chunk) {
      const uint32_t n = to - at < chunk ? to - at : chunk;
      for (uint32_t k = 0; k < n; ++k) buf[k] = byte_at(at + k, crc);
      const righal::FlashResult r = flash.write(offset + at, buf, n);
      if (r != righal::FlashResult::ok) return r;
    }
    return righal::FlashResult::ok;
  };
  const righal::FlashResult r = write_span(0, crc_start);
  if (r != righal::FlashResult::ok) return r;
  return write_span(crc_start, padded);
}

//! Reads the record at `offset` into `value` when it is of layout `layout` and intact; `value` is
//! left as it was otherwise.
template <class T>
RecordStatus load_record(righal::Flash& flash, uint32_t offset, uint16_t layout, T& value) {
  static_assert(std::is_trivially_copyable_v<T>, "a record is stored as its bytes");
  uint8_t header[record_header_bytes];
  if (flash.read(offset, header, record_header_bytes) != righal::FlashResult::ok) return RecordStatus::flash_error;
  const uint32_t magic = detail::get_le(header, 4);
  if (magic == 0xFFFFFFFFu) return RecordStatus::empty;
  if (magic != record_magic) return RecordStatus::corrupt;
  if (detail::get_le(header + 4, 2) != layout || detail::get_le(header + 6, 2) != sizeof(T)) return RecordStatus::wrong_layout;
  T read_value = value;
  uint8_t* payload = reinterpret_cast<uint8_t*>(&read_value);
  if (flash.read(offset + record_header_bytes, payload, static_cast<uint32_t>(sizeof(T))) != righal::FlashResult::ok)
    return RecordStatus::flash_error;
  uint8_t tail[4];
  if (flash.read(offset + record_header_bytes + static_cast<uint32_t>(sizeof(T)), tail, 4) != righal::FlashResult::ok)
    return RecordStatus::flash_error;
  uint32_t crc = 0xFFFFFFFFu;
  for (uint8_t b : header) crc = detail::crc32_update(crc, b);
  for (size_t k = 0; k < sizeof(T); ++k) crc = detail::crc32_update(crc, payload[k]);
  if (~crc != detail::get_le(tail, 4)) return RecordStatus::corrupt;
  value = read_value;
  return RecordStatus::ok;
}

} // namespace rigfw
