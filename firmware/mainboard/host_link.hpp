#pragma once
// What the main board answers the host on its USB link (rigfw/link_endpoint.hpp admits each
// request once): ping (pong, the payload echoed), keep_alive, identity_get (leg and joint 255: not
// a leg board), body_twist (the twist it drives from now on: mainboard_app.hpp's start_twist; a
// value that is not finite refused, bad_payload), the
// emergency stop (the robot stops; mainboard/main_board.hpp also stops every leg bus's boards) and
// reset (the latched fault stop cleared; the robot stays stopped). Anything else: not_supported.
// Frames for the leg boards never come here: main_board.hpp routes them.
#include <stdint.h>
#include <string.h>

#include "mainboard/mainboard_app.hpp"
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
  HostLink(App<S>& app, rigfw::OtaVersion firmware) : app_(app), firmware_(firmware) {}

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
        if (!repeat) app_.start_twist(t);
        return a;
      }
      case MessageId::emergency_stop: app_.stop(); return a;
      case MessageId::reset:
        if (!repeat) app_.reset();
        return a;
      default: return rigfw::link_refusal(rigfw::Fault::not_supported, 0);
    }
  }

  //! False for NaN and the infinities (x - x is NaN for both).
  static bool finite(S x) { return x - x == S(0); }

  //! body_twist's payload: v, vn, omega as binary32 floats.
  static rigfw::BodyTwist<S> twist(const uint8_t* p) {
    return {S(rigfw::bits_float(rigfw::detail::get_u32(p))), S(rigfw::bits_float(rigfw::detail::get_u32(p + 4))),
            S(rigfw::bits_float(rigfw::detail::get_u32(p + 8)))};
  }

 private:
  App<S>& app_;
  rigfw::OtaVersion firmware_;
};

} // namespace mainboard
