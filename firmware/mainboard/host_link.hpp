#pragma once
// What the main board answers the host on its USB link (rigfw/link_endpoint.hpp admits each
// request once): ping (pong, the payload echoed), keep_alive, identity_get (leg and joint 255: not
// a leg board), body_twist (the twist it drives from now on: mainboard_app.hpp's start_twist; a
// value that is not finite refused, bad_payload), twist_stream and joint_stream (a row of timed
// twists or legs' references, mainboard/timed_stream.hpp: answered with the stream's state; a full
// queue refused, queue_full, for the host to send again; a row out of order or not finite,
// bad_payload), joint_position (a spring joint's posture reference), telemetry_rate
// (mainboard/telemetry_record.hpp: the records' period in ms, 0 none), the
// emergency stop (the robot stops; mainboard/main_board.hpp also stops every leg bus's boards) and
// reset (the latched fault stop cleared; the robot stays stopped). Anything else: not_supported.
// Frames for the leg boards never come here: main_board.hpp routes them.
#include <stdint.h>
#include <string.h>

#include "mainboard/mainboard_app.hpp"
#include "mainboard/telemetry_record.hpp"
#include "mainboard/timed_stream.hpp"
#include "rigfw/leg_board_link.hpp"
#include "rigfw/link_endpoint.hpp"
#include "rigfw/ota_image.hpp"
#include "rigfw/param_messages.hpp"

namespace mainboard {

//! identity's leg and joint for a board that is not on a leg.
inline constexpr uint8_t not_a_leg_board = 255;

template <class S>
class HostLink final : public rigfw::LinkHandler {
 public:
  HostLink(App<S>& app, TimedStream<S>& stream, TelemetrySchedule& telemetry, rigfw::OtaVersion firmware)
      : app_(app), stream_(stream), telemetry_(telemetry), firmware_(firmware) {}

  //! The board's clock now and the app's next tick, for the next requests (twist_stream's).
  void set_clock(uint32_t now_us, uint32_t next_tick_us) {
    now_us_ = now_us;
    next_tick_us_ = next_tick_us;
  }

  rigfw::LinkAnswer handle(rigfw::MessageId id, const uint8_t* payload, uint8_t len, bool repeat, uint8_t* reply) override {
    using rigfw::MessageId;
    rigfw::LinkAnswer a;
    switch (id) {
      case MessageId::ping:
        for (uint8_t k = 0; k < len; ++k) reply[k] = payload[k];
        return rigfw::link_data(MessageId::pong, len);
      case MessageId::keep_alive: return a;
      case MessageId::identity_get:
        return rigfw::link_data(MessageId::identity, static_cast<uint8_t>(rigfw::put_identity(
                                                         reply, rigfw::make_identity(not_a_leg_board, not_a_leg_board, firmware_))));
      case MessageId::body_twist: {
        // a twist that is not a number, or infinite, would reach every wheel's reference
        const rigfw::BodyTwist<S> t = twist(payload);
        if (!finite(t.v) || !finite(t.vn) || !finite(t.omega)) return rigfw::link_refusal(rigfw::Fault::bad_payload, 0);
        if (!repeat) {
          stream_.cancel();
          app_.start_twist(t);
        }
        return a;
      }
      case MessageId::twist_stream: return stream_row(StreamKind::twist, payload, repeat, reply);
      case MessageId::joint_stream: return stream_row(StreamKind::joints, payload, repeat, reply);
      case MessageId::joint_position: {
        const S theta = S(rigfw::bits_float(rigfw::detail::get_u32(payload + 2)));
        if (!finite(theta) || payload[0] >= wheel_leg_count || payload[1] < 1 || payload[1] > 2)
          return rigfw::link_refusal(rigfw::Fault::bad_payload, 0);
        if (!repeat) (void)app_.set_joint_position(payload[0], payload[1], theta);
        return a;
      }
      case MessageId::telemetry_rate:
        // records every period_ms from the next tick on (mainboard/telemetry_record.hpp); 0 stops them
        telemetry_.period_ms = static_cast<uint16_t>(payload[0] | payload[1] << 8);
        telemetry_.seq = 0;
        return a;
      case MessageId::emergency_stop:
        stream_.cancel();
        app_.stop();
        return a;
      case MessageId::reset:
        if (!repeat) {
          stream_.cancel();
          app_.reset();
        }
        return a;
      default: return rigfw::link_refusal(rigfw::Fault::not_supported, 0);
    }
  }

  //! stream_state's payload: the stream's clock now, its room, its late rows.
  static uint8_t put_stream_state(uint8_t* reply, int32_t stream_time_us, uint8_t free, uint16_t late) {
    rigfw::detail::put_u32(reply, static_cast<uint32_t>(stream_time_us));
    reply[4] = free;
    rigfw::detail::put_u16(reply + 5, late);
    return 7;
  }

  //! False for NaN and the infinities (x - x is NaN for both).
  static bool finite(S x) { return x - x == S(0); }

  //! body_twist's payload: v, vn, omega as binary32 floats.
  static rigfw::BodyTwist<S> twist(const uint8_t* p) {
    return {S(rigfw::bits_float(rigfw::detail::get_u32(p))), S(rigfw::bits_float(rigfw::detail::get_u32(p + 4))),
            S(rigfw::bits_float(rigfw::detail::get_u32(p + 8)))};
  }

 private:
  rigfw::LinkAnswer stream_row(StreamKind kind, const uint8_t* payload, bool repeat, uint8_t* reply) {
    // the row's values, each a finite number
    typename TimedStream<S>::Values v = {};
    const uint8_t n = TimedStream<S>::values_of(kind);
    for (uint8_t k = 0; k < n; ++k) {
      v[k] = S(rigfw::bits_float(rigfw::detail::get_u32(payload + 4 + 4 * k)));
      // a joint stream's theta may be NaN: that joint keeps its posture
      const bool theta = kind == StreamKind::joints && k % joint_values_per_leg >= 2;
      if (!finite(v[k]) && !(theta && v[k] != v[k])) return rigfw::link_refusal(rigfw::Fault::bad_payload, 0);
    }
    if (!repeat) {
      using Take = typename TimedStream<S>::Take;
      const Take took = stream_.push(now_us_, next_tick_us_, rigfw::detail::get_u32(payload), kind, v, payload[4 + 4 * n]);
      if (took == Take::full) return rigfw::link_refusal(rigfw::Fault::queue_full, TimedStream<S>::capacity);
      if (took == Take::not_started) return rigfw::link_refusal(rigfw::Fault::no_stream, 0);
      if (took != Take::taken) return rigfw::link_refusal(rigfw::Fault::bad_payload, static_cast<uint8_t>(took));
    }
    return rigfw::link_data(rigfw::MessageId::stream_state,
                            put_stream_state(reply, stream_.stream_time_us(now_us_), stream_.free(), stream_.late()));
  }

  App<S>& app_;
  TimedStream<S>& stream_;
  TelemetrySchedule& telemetry_;
  rigfw::OtaVersion firmware_;
  uint32_t now_us_ = 0, next_tick_us_ = 0;
};

} // namespace mainboard
