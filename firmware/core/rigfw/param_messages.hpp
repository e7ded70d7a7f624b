#pragma once
// The payloads of the parameter and identity messages (rigfw/message_ids.hpp), little-endian,
// field by field as the frame header:
//   param_list   index:u16            ->  param_info   index:u16 count:u16 type:u8 name (0-32 bytes)
//   param_get    index:u16            ->  param_value  index:u16 type:u8 value:4 bytes
//   param_set    index:u16 value:4 bytes
//   identity     leg:u8 joint:u8 firmware major:u8 minor:u8 patch:u8 schema_hash:u32
//   identity_set leg:u8 joint:u8
//   encoder_calibrate encoder:u8      ->  encoder_offsets link:f32 motor:f32
// A type byte holds the value's type in its low 7 bits (0: IEEE-754 binary32, the only one) and
// read-only in its high bit.
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "rigfw/frame.hpp"

namespace rigfw {

inline constexpr uint8_t param_type_f32 = 0;
inline constexpr uint8_t param_type_read_only = 0x80;
inline constexpr size_t param_name_max = 32;
inline constexpr size_t param_value_bytes = 7;
inline constexpr size_t identity_bytes = 9;
inline constexpr size_t encoder_offsets_bytes = 8;

//! encoder_calibrate's encoder byte.
enum class EncoderChoice : uint8_t { link = 0, motor = 1, both = 255 };

//! A float's bits, as the wire carries them (memcpy: no aliasing).
inline uint32_t float_bits(float v) {
  uint32_t b;
  memcpy(&b, &v, sizeof b);
  return b;
}
inline float bits_float(uint32_t b) {
  float v;
  memcpy(&v, &b, sizeof v);
  return v;
}

//! param_info: `name` cut at param_name_max bytes. Returns the payload bytes.
inline size_t put_param_info(uint8_t* out, uint16_t index, uint16_t count, uint8_t type, const char* name) {
  detail::put_u16(out, index);
  detail::put_u16(out + 2, count);
  out[4] = type;
  size_t n = 0;
  for (; n < param_name_max && name[n] != '\0'; ++n) out[5 + n] = static_cast<uint8_t>(name[n]);
  return 5 + n;
}

inline size_t put_param_value(uint8_t* out, uint16_t index, uint8_t type, float value) {
  detail::put_u16(out, index);
  out[2] = type;
  detail::put_u32(out + 3, float_bits(value));
  return param_value_bytes;
}

//! param_set's payload (the table has checked its length: 6 bytes).
inline void get_param_set(const uint8_t* in, uint16_t& index, float& value) {
  index = detail::get_u16(in);
  value = bits_float(detail::get_u32(in + 2));
}

struct Identity {
  uint8_t leg = 0;
  uint8_t joint = 0;
  uint8_t major = 0, minor = 0, patch = 0; //!< the running firmware's version
  uint32_t schema_hash = 0;
};

inline size_t put_identity(uint8_t* out, const Identity& id) {
  out[0] = id.leg;
  out[1] = id.joint;
  out[2] = id.major;
  out[3] = id.minor;
  out[4] = id.patch;
  detail::put_u32(out + 5, id.schema_hash);
  return identity_bytes;
}

inline size_t put_encoder_offsets(uint8_t* out, float link, float motor) {
  detail::put_u32(out, float_bits(link));
  detail::put_u32(out + 4, float_bits(motor));
  return encoder_offsets_bytes;
}

} // namespace rigfw
