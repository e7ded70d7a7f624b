#pragma once
// What every board of a leg bus answers alike (the joint boards' joint/joint_link.hpp and the hip
// board's hip/hip_link.hpp call it first, then take their own messages):
//   ping          pong, the payload echoed
//   keep_alive    nothing but the answer
//   identity_get  identity: leg, joint, the running firmware's version, the schema's hash
//   param_*       the board's store (rigfw/param_service.hpp); set and save refused
//                 (refused_in_state, detail: the state) in READY and RUNNING: a flash write stalls
//                 the CPU for milliseconds, and gains change only at rest
//   ota_*         the board's update (rigfw/ota_service.hpp); all but query and status refused in READY
//                 and RUNNING, for the same reason (the SAMD21 stalls 6 ms a row erased)
#include <stddef.h>
#include <stdint.h>

#include "rigfw/board_state.hpp"
#include "rigfw/link_endpoint.hpp"
#include "rigfw/ota_image.hpp"
#include "rigfw/ota_service.hpp"
#include "rigfw/ota_transfer.hpp"
#include "rigfw/param_messages.hpp"
#include "rigfw/param_service.hpp"
#include "righal/image_verifier.hpp"

namespace rigfw {

//! What answer_leg_board() made of a request.
enum class LegBoardAnswer : uint8_t {
  not_common = 0, //!< a message of the board's own: the board answers it
  answered = 1,   //!< `answer` holds the answer
  params_set = 2, //!< answered, and a parameter changed: the board applies its store again
};

//! A version field of identity (one byte on the wire: 255 stands for anything larger).
constexpr uint8_t version_byte(uint16_t v) { return v > 255 ? uint8_t{255} : static_cast<uint8_t>(v); }

constexpr Identity make_identity(uint8_t leg, uint8_t joint, OtaVersion firmware) {
  Identity id;
  id.leg = leg;
  id.joint = joint;
  id.major = version_byte(firmware.major);
  id.minor = version_byte(firmware.minor);
  id.patch = version_byte(firmware.patch);
  id.schema_hash = schema_hash;
  return id;
}

//! True in the states where a board's settings must not change.
constexpr bool board_active(BoardState s) { return s == BoardState::ready || s == BoardState::running; }

//! What a leg board's common messages work on.
template <size_t N>
struct LegBoardParts {
  ParamStore<N>& params;
  righal::Flash& flash; //!< the parameters' and the image slots'
  OtaTransfer& ota;
  righal::ImageVerifier& verifier;
  OtaBoard board; //!< the image type this board runs
};

//! The common messages of a leg board in state `state` with identity `identity`.
template <size_t N>
LegBoardAnswer answer_leg_board(MessageId id, const uint8_t* payload, uint8_t len, bool repeat, uint8_t* reply, BoardState state,
                                const Identity& identity, const LegBoardParts<N>& parts, LinkAnswer& answer) {
  answer = LinkAnswer{};
  if (is_ota_message(id)) {
    if (!is_ota_reading(id) && board_active(state)) answer = link_refusal(Fault::refused_in_state, static_cast<uint8_t>(state));
    else answer = answer_ota(parts.ota, parts.flash, parts.board, parts.verifier, id, payload, len, repeat, reply);
    return LegBoardAnswer::answered;
  }
  switch (id) {
    case MessageId::ping:
      for (uint8_t k = 0; k < len; ++k) reply[k] = payload[k];
      answer = link_data(MessageId::pong, len);
      return LegBoardAnswer::answered;
    case MessageId::keep_alive: return LegBoardAnswer::answered;
    case MessageId::identity_get:
      answer = link_data(MessageId::identity, static_cast<uint8_t>(put_identity(reply, identity)));
      return LegBoardAnswer::answered;
    default: break;
  }
  if (!is_param_message(id)) return LegBoardAnswer::not_common;
  const bool changes = id == MessageId::param_set || id == MessageId::param_save;
  if (changes && board_active(state)) {
    answer = link_refusal(Fault::refused_in_state, static_cast<uint8_t>(state));
    return LegBoardAnswer::answered;
  }
  answer = answer_param(parts.params, parts.flash, id, payload, repeat, reply);
  return id == MessageId::param_set && answer.fault == Fault::none ? LegBoardAnswer::params_set : LegBoardAnswer::answered;
}

} // namespace rigfw
