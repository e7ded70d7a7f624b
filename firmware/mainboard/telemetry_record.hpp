#pragma once
// The main board's telemetry record (message telemetry, sent to the host every telemetry_rate
// period once asked), written here and read here, so board and host share one layout. Each
// record is taken at an app tick. Little-endian, f32 IEEE-754 binary32:
//   board_us:u32                  the main board's clock at the tick
//   x y theta:f32                 the pose its tracker used (odometry, or the measured pose)
//   v vn omega:f32                the body twist measured from the wheels
//   v_ref vn_ref omega_ref:f32    the body twist commanded
//   drive:u8 fault_stop:u8        mainboard::Drive; 1 when a board's fault stopped the robot
//   per leg l = 0..3:
//     steer wheel theta1 theta2:f32   the hip angle, the wheel's rim speed, the link angles
//     state0 state1 state2:u8         the boards' states (rigfw::BoardState: hip, joint 1, 2)
//     at0 at1 at2:u32                 the main board's clock when each board's state arrived
// Per-hop time: a board's state is what it sent at its slot of the leg bus's cycle, `at` the main
// board's time of its arrival; the host adds its own receive time.
#include <stddef.h>
#include <stdint.h>

#include "mainboard/mainboard_app.hpp"
#include "rigfw/frame.hpp"
#include "rigfw/param_messages.hpp"

namespace mainboard {

inline constexpr size_t telemetry_leg_bytes = 4 * 4 + 3 + 3 * 4;
inline constexpr size_t telemetry_record_bytes = 4 + 9 * 4 + 2 + wheel_leg_count * telemetry_leg_bytes;
static_assert(telemetry_record_bytes <= rigfw::max_payload_bytes);

//! One record, as floats and integers.
struct TelemetryRecord {
  uint32_t board_us = 0;
  float pose[3] = {}, twist[3] = {}, twist_ref[3] = {};
  uint8_t drive = 0, fault_stop = 0;
  struct Leg {
    float steer = 0, wheel = 0, theta1 = 0, theta2 = 0;
    uint8_t state[3] = {};
    uint32_t at_us[3] = {};
  } leg[wheel_leg_count];
};

//! When the host wants records: every period_ms (0: never), counted by seq (1, 2, ..., never 0).
//! Records go at the app's ticks, so a period that is not a whole number of ticks is kept on
//! average: a record is due at the first tick at or after its time.
struct TelemetrySchedule {
  uint16_t period_ms = 0;
  uint32_t next_us = 0;
  uint16_t seq = 0; //!< the last record's; 0: none since the rate was set
  //! A record is due at `now_us` (the first at once).
  bool due(uint32_t now_us) {
    if (period_ms == 0) return false;
    const uint32_t period_us = uint32_t(period_ms) * 1000u;
    if (seq != 0 && static_cast<int32_t>(now_us - next_us) < 0) return false;
    // the next one's time; a schedule fallen a whole period behind starts again from now
    next_us = seq != 0 && static_cast<int32_t>(now_us - next_us) < static_cast<int32_t>(period_us) ? next_us + period_us : now_us + period_us;
    seq = static_cast<uint16_t>(seq == 0xFFFF ? 1 : seq + 1);
    return true;
  }
};

namespace detail {
inline uint8_t* put_f32(uint8_t* p, float v) {
  rigfw::detail::put_u32(p, rigfw::float_bits(v));
  return p + 4;
}
inline const uint8_t* get_f32(const uint8_t* p, float& v) {
  v = rigfw::bits_float(rigfw::detail::get_u32(p));
  return p + 4;
}
} // namespace detail

//! Writes `r`; returns telemetry_record_bytes.
inline size_t put_telemetry(uint8_t* out, const TelemetryRecord& r) {
  uint8_t* p = out;
  rigfw::detail::put_u32(p, r.board_us);
  p += 4;
  for (float v : r.pose) p = detail::put_f32(p, v);
  for (float v : r.twist) p = detail::put_f32(p, v);
  for (float v : r.twist_ref) p = detail::put_f32(p, v);
  *p++ = r.drive;
  *p++ = r.fault_stop;
  for (const auto& l : r.leg) {
    p = detail::put_f32(detail::put_f32(detail::put_f32(detail::put_f32(p, l.steer), l.wheel), l.theta1), l.theta2);
    for (uint8_t s : l.state) *p++ = s;
    for (uint32_t t : l.at_us) {
      rigfw::detail::put_u32(p, t);
      p += 4;
    }
  }
  return static_cast<size_t>(p - out);
}

//! Reads a record; false when `len` is not a record's.
inline bool get_telemetry(const uint8_t* in, size_t len, TelemetryRecord& r) {
  if (len != telemetry_record_bytes) return false;
  const uint8_t* p = in;
  r.board_us = rigfw::detail::get_u32(p);
  p += 4;
  for (float& v : r.pose) p = detail::get_f32(p, v);
  for (float& v : r.twist) p = detail::get_f32(p, v);
  for (float& v : r.twist_ref) p = detail::get_f32(p, v);
  r.drive = *p++;
  r.fault_stop = *p++;
  for (auto& l : r.leg) {
    p = detail::get_f32(detail::get_f32(detail::get_f32(detail::get_f32(p, l.steer), l.wheel), l.theta1), l.theta2);
    for (uint8_t& s : l.state) s = *p++;
    for (uint32_t& t : l.at_us) {
      t = rigfw::detail::get_u32(p);
      p += 4;
    }
  }
  return true;
}

} // namespace mainboard
