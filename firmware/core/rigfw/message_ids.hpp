#pragma once
// The bus's schema: every message id and every fault code, fixed numbers grouped by purpose, each
// written once in the tables below; the enums, the length checks and the schema hash are all
// generated from them (doc/design.md, Wire schema). A change to a row changes the hash, so a host
// and a board built from different tables see it in each other's HELLO.
// Payload layouts, little-endian (f32: IEEE-754 binary32):
//   hello            schema_version:u16 schema_hash:u32 session:u16 peer_session:u16 next_seq:u16
//   ping / pong      0-240 bytes, echoed back unchanged (a host time stamp, for round trips)
//   ack / nack       session:u16 seq:u16 msg_id:u8 fault:u8 detail:u8 of the frame answered
//   joint/hip reference and state: the leg messages' own byte layout (rigfw/leg_message_codec.hpp)
//   leg_fault        leg:u8 joint:u8 fault:u8 (the board's latched fault, rigfw/leg_fault.hpp)
//   param_list       index:u16  ->  param_info index:u16 count:u16 type:u8 name (0-32 bytes)
//   param_get        index:u16  ->  param_value index:u16 type:u8 value:4 bytes
//   param_set        index:u16 value:4 bytes;  param_save: nothing (writes the store to flash)
//   emergency_stop, reset, keep_alive, identity_get: nothing
//   body_twist       v:f32 vn:f32 omega:f32, the body origin's twist in the body frame (m/s, rad/s)
//                    the main board drives until the next, a stop or its host watchdog
//   twist_stream     t_us:u32 v:f32 vn:f32 omega:f32 flags:u8 (1: first, a new stream; 2: last, the
//                    robot stops after it), a body twist at its time on the stream's clock
//                    (mainboard/timed_stream.hpp)  ->  stream_state stream_time_us:i32 free:u8
//                    late:u16 (the main board's stream time now, the rows it has room for, the
//                    rows that came after their time)
//   joint_stream     t_us:u32, per leg 0-3 steer:f32 wheel:f32 (rim, m/s) theta1:f32 theta2:f32,
//                    flags:u8: the legs' references at their time, as twist_stream (a theta NaN:
//                    that joint keeps its posture)  ->  stream_state
//   joint_position   leg:u8 joint:u8 (1, 2) theta:f32: the main board holds that spring joint there
//   identity         leg:u8 joint:u8 firmware major:u8 minor:u8 patch:u8 schema_hash:u32
//   identity_set     leg:u8 joint:u8
//   encoder_calibrate  encoder:u8 (0 link, 1 motor, 255 both)  ->  encoder_offsets link:f32 motor:f32
//   telemetry_rate   period_ms:u16 (0 stops);  telemetry: up to 240 bytes of the main board's record
//   ota_start        image_bytes:u32;  ota_chunk  offset:u32 data (0-236 bytes);  ota_query: nothing
//   ota_finish       flags:u8 (bit 0: a downgrade allowed; bit 1: the host confirms after the
//                    self-test);  ota_confirm, ota_rollback, ota_reboot (then a restart): nothing
//   ota_progress     status:u8 (rigfw::OtaStageStatus) next_offset:u32 check:u8 (rigfw::OtaCheck),
//                    the answer to every ota request but the status (rigfw/ota_service.hpp)
//   ota_status       nothing  ->  ota_slots phase:u8 (rigfw::BootPhase), then for the primary and
//                    the secondary slot valid:u8 major:u16 minor:u16 patch:u16 (valid 0: no header),
//                    then self_test:u8 (rigfw::SelfTestState) failure:u8 (rigfw::SelfTestFailure)
//   ota_fetch        ip:4 port:u16 image_bytes:u32 flags:u8 (ota_finish's) path (the rest, from
//                    '/'): fetch the image over WiFi by HTTP ranges (rigfw/ota_fetch.hpp)  ->  ota_progress
//   ota_fetch_status nothing  ->  ota_fetch_state state:u8 status:u8 next_offset:u32 check:u8
//                    http_status:u16 cuts:u16 body_bytes:u32 reserved:3
#include <stddef.h>
#include <stdint.h>

#include "rigfw/crc32c.hpp"
#include "rigfw/leg_message_codec.hpp"

namespace rigfw {

inline constexpr uint16_t schema_version = 5; //!< raised with every change to the tables (2: body_twist; 3: the ota messages; 4: the timed streams; 5: ota_reboot, the self-test in ota_slots, the fetch over WiFi)

//! What a message is for; each purpose owns a fixed range of ids.
enum class MessageGroup : uint8_t { link = 0, legs = 1, parameters = 2, control = 3, identity = 4, telemetry = 5, ota = 6 };

struct MessageGroupRange {
  MessageGroup group;
  uint8_t first;
  uint8_t last;
};

inline constexpr MessageGroupRange message_group_ranges[] = {
    {MessageGroup::link, 0x01, 0x0F},       {MessageGroup::legs, 0x10, 0x1F},     {MessageGroup::parameters, 0x20, 0x2F},
    {MessageGroup::control, 0x30, 0x3F},    {MessageGroup::identity, 0x40, 0x4F}, {MessageGroup::telemetry, 0x50, 0x5F},
    {MessageGroup::ota, 0xE0, 0xEF}, // kept for the over-the-air update's messages
};

// The message table: name, id, group, least and most payload bytes.
#define RIGFW_MESSAGE_TABLE(X)                          \
  X(hello, 0x01, link, 12, 12)                          \
  X(ping, 0x02, link, 0, 240)                           \
  X(pong, 0x03, link, 0, 240)                           \
  X(keep_alive, 0x04, link, 0, 0)                       \
  X(ack, 0x05, link, 7, 7)                              \
  X(nack, 0x06, link, 7, 7)                             \
  X(joint_reference, 0x10, legs, 11, 11)                \
  X(hip_reference, 0x11, legs, 11, 11)                  \
  X(joint_state, 0x12, legs, 29, 29)                    \
  X(hip_state, 0x13, legs, 33, 33)                      \
  X(leg_fault, 0x14, legs, 3, 3)                        \
  X(param_list, 0x20, parameters, 2, 2)                 \
  X(param_info, 0x21, parameters, 5, 37)                \
  X(param_get, 0x22, parameters, 2, 2)                  \
  X(param_value, 0x23, parameters, 7, 7)                \
  X(param_set, 0x24, parameters, 6, 6)                  \
  X(param_save, 0x25, parameters, 0, 0)                 \
  X(emergency_stop, 0x30, control, 0, 0)                \
  X(reset, 0x31, control, 0, 0)                         \
  X(body_twist, 0x32, control, 12, 12)                  \
  X(twist_stream, 0x33, control, 17, 17)                \
  X(stream_state, 0x34, control, 7, 7)                  \
  X(joint_stream, 0x35, control, 69, 69)                \
  X(joint_position, 0x36, control, 6, 6)                \
  X(identity_get, 0x40, identity, 0, 0)                 \
  X(identity, 0x41, identity, 9, 9)                     \
  X(identity_set, 0x42, identity, 2, 2)                 \
  X(encoder_calibrate, 0x43, identity, 1, 1)            \
  X(encoder_offsets, 0x44, identity, 8, 8)              \
  X(telemetry_rate, 0x50, telemetry, 2, 2)              \
  X(telemetry, 0x51, telemetry, 0, 240)                 \
  X(ota_start, 0xE0, ota, 4, 4)                         \
  X(ota_chunk, 0xE1, ota, 4, 240)                       \
  X(ota_query, 0xE2, ota, 0, 0)                         \
  X(ota_finish, 0xE3, ota, 1, 1)                        \
  X(ota_progress, 0xE4, ota, 6, 6)                      \
  X(ota_confirm, 0xE5, ota, 0, 0)                       \
  X(ota_rollback, 0xE6, ota, 0, 0)                      \
  X(ota_status, 0xE7, ota, 0, 0)                        \
  X(ota_slots, 0xE8, ota, 17, 17)                       \
  X(ota_reboot, 0xE9, ota, 0, 0)                        \
  X(ota_fetch, 0xEA, ota, 12, 240)                      \
  X(ota_fetch_status, 0xEB, ota, 0, 0)                  \
  X(ota_fetch_state, 0xEC, ota, 18, 18)

// The fault table: name, code, and what the optional detail byte of a NACK then holds. Ranges:
// 0x01-0x0F the frame's content, 0x10-0x1F sessions, 0x20-0x2F the board's state, 0x30-0x3F
// parameters, 0x40-0x4F calibration, 0xE0-0xEF kept for the over-the-air update.
#define RIGFW_FAULT_TABLE(X)                                                        \
  X(none, 0x00)              /* success: the fault of every ACK */                  \
  X(unknown_message, 0x01)   /* an id not in the table (detail: 0) */               \
  X(bad_payload, 0x02)       /* a length outside the table's bounds, or a value */  \
  X(wrong_schema, 0x03)      /* a HELLO whose schema version or hash differs */     \
  X(not_supported, 0x04)     /* a message this board does not take */               \
  X(no_session, 0x10)        /* no HELLO from the sender since this board started */ \
  X(stale_session, 0x11)     /* a session the sender has since replaced */          \
  X(stale_seq, 0x12)         /* a seq older than the receive window */              \
  X(refused_in_state, 0x20)  /* detail: the board state (rigfw/board_state.hpp) */  \
  X(board_faulted, 0x21)     /* detail: the latched fault (rigfw/leg_fault.hpp) */  \
  X(queue_full, 0x22)        /* detail: the queue's capacity; sent again later */   \
  X(no_stream, 0x23)         /* a stream's row with none open: never started, ended, \
                                or cancelled by a stop or the host watchdog */       \
  X(unknown_parameter, 0x30) /* an index past the store's count */                  \
  X(read_only, 0x31)                                                                \
  X(out_of_range, 0x32)      /* a value outside the parameter's limits */           \
  X(flash_failed, 0x33)      /* detail: righal::FlashResult */                      \
  X(calibration_failed, 0x40) /* detail: the encoder that did not answer */

//! Every message id.
enum class MessageId : uint8_t {
#define RIGFW_MESSAGE_ENUM(name, id, group, min_len, max_len) name = id,
  RIGFW_MESSAGE_TABLE(RIGFW_MESSAGE_ENUM)
#undef RIGFW_MESSAGE_ENUM
};

//! Every fault code an ACK or NACK carries.
enum class Fault : uint8_t {
#define RIGFW_FAULT_ENUM(name, code) name = code,
  RIGFW_FAULT_TABLE(RIGFW_FAULT_ENUM)
#undef RIGFW_FAULT_ENUM
};

//! One row of the message table.
struct MessageInfo {
  MessageId id;
  MessageGroup group;
  uint8_t min_len;
  uint8_t max_len;
  const char* name;
};

inline constexpr MessageInfo message_table[] = {
#define RIGFW_MESSAGE_ROW(name, id, group, min_len, max_len) {MessageId::name, MessageGroup::group, min_len, max_len, #name},
    RIGFW_MESSAGE_TABLE(RIGFW_MESSAGE_ROW)
#undef RIGFW_MESSAGE_ROW
};

struct FaultInfo {
  Fault code;
  const char* name;
};

inline constexpr FaultInfo fault_table[] = {
#define RIGFW_FAULT_ROW(name, code) {Fault::name, #name},
    RIGFW_FAULT_TABLE(RIGFW_FAULT_ROW)
#undef RIGFW_FAULT_ROW
};

//! The row of `id`, or nullptr for a number the table does not hold.
constexpr const MessageInfo* find_message(uint8_t id) {
  for (const MessageInfo& m : message_table)
    if (static_cast<uint8_t>(m.id) == id) return &m;
  return nullptr;
}

//! The name of a message id ("unknown" for a number not in the table).
constexpr const char* message_name(uint8_t id) {
  const MessageInfo* m = find_message(id);
  return m != nullptr ? m->name : "unknown";
}

//! The name of a fault code ("unknown" for a number not in the table).
constexpr const char* fault_name(Fault f) {
  for (const FaultInfo& r : fault_table)
    if (r.code == f) return r.name;
  return "unknown";
}

//! What a receiver answers a frame's id and length with before acting on it: none, or the fault.
constexpr Fault check_message(uint8_t id, size_t len) {
  const MessageInfo* m = find_message(id);
  if (m == nullptr) return Fault::unknown_message;
  return len < m->min_len || len > m->max_len ? Fault::bad_payload : Fault::none;
}

namespace detail {

// every id in its group's range, no id or fault code twice, no length past a frame's payload
constexpr bool message_table_consistent() {
  for (const MessageInfo& m : message_table) {
    bool in_range = false;
    for (const MessageGroupRange& r : message_group_ranges)
      if (r.group == m.group) in_range = static_cast<uint8_t>(m.id) >= r.first && static_cast<uint8_t>(m.id) <= r.last;
    if (!in_range || m.min_len > m.max_len || m.max_len > 240) return false;
    for (const MessageInfo& o : message_table)
      if (&o != &m && o.id == m.id) return false;
  }
  for (const FaultInfo& f : fault_table)
    for (const FaultInfo& o : fault_table)
      if (&o != &f && o.code == f.code) return false;
  return true;
}
static_assert(message_table_consistent(), "the message table: an id outside its group's range, a repeated id or code, or a bad length");

constexpr uint32_t crc32c_byte(uint32_t reg, uint8_t b) { return crc32c_update(reg, &b, 1); }
constexpr uint32_t crc32c_text(uint32_t reg, const char* s) {
  for (; *s != '\0'; ++s) reg = crc32c_byte(reg, static_cast<uint8_t>(*s));
  return crc32c_byte(reg, 0);
}

// the CRC-32C of the tables written out row by row: version, then each message's id, group,
// lengths and name, then each fault's code and name
constexpr uint32_t compute_schema_hash() {
  uint32_t reg = crc32c_init;
  reg = crc32c_byte(reg, static_cast<uint8_t>(schema_version));
  reg = crc32c_byte(reg, static_cast<uint8_t>(schema_version >> 8));
  for (const MessageInfo& m : message_table) {
    reg = crc32c_byte(reg, static_cast<uint8_t>(m.id));
    reg = crc32c_byte(reg, static_cast<uint8_t>(m.group));
    reg = crc32c_byte(reg, m.min_len);
    reg = crc32c_byte(reg, m.max_len);
    reg = crc32c_text(reg, m.name);
  }
  for (const FaultInfo& f : fault_table) {
    reg = crc32c_byte(reg, static_cast<uint8_t>(f.code));
    reg = crc32c_text(reg, f.name);
  }
  return reg ^ crc32c_xorout;
}

} // namespace detail

//! The hash of this schema, computed by the compiler from the tables; sent in HELLO.
inline constexpr uint32_t schema_hash = detail::compute_schema_hash();

// the leg messages' lengths in the table are their codec's
constexpr uint8_t message_min_len(MessageId id) { return find_message(static_cast<uint8_t>(id))->min_len; }
static_assert(message_min_len(MessageId::joint_reference) == reference_message_bytes &&
                  message_min_len(MessageId::hip_reference) == reference_message_bytes &&
                  message_min_len(MessageId::joint_state) == joint_state_message_bytes &&
                  message_min_len(MessageId::hip_state) == hip_state_message_bytes,
              "the message table's leg message lengths differ from rigfw/leg_message_codec.hpp");

} // namespace rigfw
