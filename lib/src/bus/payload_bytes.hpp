#pragma once
// A request's or an answer's payload on the host, little-endian as the wire schema writes it
// (rigfw/message_ids.hpp): appended to a byte vector, or read from one (bounds checked).
#include <cstdint>
#include <vector>

#include "rigfw/param_messages.hpp"

namespace rig::bus::payload {

inline std::vector<std::uint8_t> u16(std::uint16_t v) { return {static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v >> 8)}; }
inline void put_u32(std::vector<std::uint8_t>& p, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) p.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
}
//! A number as the binary32 float the boards take.
inline void put_f32(std::vector<std::uint8_t>& p, double v) { put_u32(p, rigfw::float_bits(static_cast<float>(v))); }
inline std::uint16_t get_u16(const std::vector<std::uint8_t>& p, std::size_t at) {
  return static_cast<std::uint16_t>(p.at(at) | p.at(at + 1) << 8);
}
inline std::uint32_t get_u32(const std::vector<std::uint8_t>& p, std::size_t at) {
  return static_cast<std::uint32_t>(get_u16(p, at)) | static_cast<std::uint32_t>(get_u16(p, at + 2)) << 16;
}

} // namespace rig::bus::payload
