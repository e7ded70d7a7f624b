#pragma once
// The hip/wheel board on its leg bus (joint 0 of each leg): what it does with each request the
// link's answering end admits (rigfw/link_endpoint.hpp). Ping, keep-alive, identity_get, the
// parameters and the update as every leg board (rigfw/leg_board_link.hpp: set, save and the
// update's writes refused in READY and RUNNING; a set takes effect at once); then its own:
//   hip_reference     the hip angle and wheel speed wanted, with the mode (hip/hip_app.hpp: run or
//                     hold starts an IDLE board); answered with the board's state. A reference for
//                     another board than this one's identity is refused (bad_payload)
//   emergency_stop    both motors off at once, EMERGENCY latched until a reset
//   reset             IDLE at the next period, the fault cleared
//   identity_set      leg 0-3 (joint 0: the hip board is always joint 0), saved to flash at once;
//                     the board takes it (its address, identity_get's answer) at its next start
//   encoder_calibrate encoder 0 (the hip's): its present reading becomes its zero (not while
//                     running); answered with the offset in counts (the second field 0: the
//                     wheel's counter needs no zero)
// Everything else: not_supported.
#include <stdint.h>

#include "hip/hip_app.hpp"
#include "hip/hip_params.hpp"
#include "rigfw/bus_address.hpp"
#include "rigfw/leg_board_link.hpp"
#include "rigfw/leg_message_codec.hpp"
#include "rigfw/link_endpoint.hpp"
#include "rigfw/ota_image.hpp"

namespace hip {

//! The bus address a hip board's parameters give it.
inline uint8_t link_address(const ParamStore& params) {
  return rigfw::leg_board_address(static_cast<uint8_t>(param(params, Param::leg)), rigfw::hip_board);
}

template <class S>
class HipLink final : public rigfw::LinkHandler {
 public:
  //! `firmware`: the running image's version, for identity.
  //! `ota` and `verifier`: the board's update (its transfer over the bus, the image check).
  HipLink(App<S>& app, Io<S>& io, ParamStore& params, righal::Flash& flash, rigfw::OtaTransfer& ota, righal::ImageVerifier& verifier,
           rigfw::OtaVersion firmware)
      : app_(app), io_(io), params_(params), flash_(flash), parts_{params, flash, ota, verifier, rigfw::OtaBoard::hip},
        identity_(rigfw::make_identity(static_cast<uint8_t>(param(params, Param::leg)), rigfw::hip_board, firmware)) {}

  rigfw::LinkAnswer handle(rigfw::MessageId id, const uint8_t* payload, uint8_t len, bool repeat, uint8_t* reply) override {
    using rigfw::MessageId;
    rigfw::LinkAnswer a;
    switch (rigfw::answer_leg_board(id, payload, len, repeat, reply, app_.state(), identity(), parts_, a)) {
      case rigfw::LegBoardAnswer::params_set: reconfigure(); return a;
      case rigfw::LegBoardAnswer::answered: return a;
      case rigfw::LegBoardAnswer::not_common: break;
    }
    switch (id) {
      case MessageId::hip_reference: return reference(payload, len, repeat, reply);
      case MessageId::emergency_stop: app_.stop(io_); return a;
      case MessageId::reset:
        if (!repeat) app_.reset();
        return a;
      case MessageId::identity_set: return set_identity(payload, repeat);
      case MessageId::encoder_calibrate: return calibrate(payload[0], repeat, reply);
      default: return rigfw::link_refusal(rigfw::Fault::not_supported, 0);
    }
  }

  //! The identity the board started with, its bus address's (identity_set takes effect at the
  //! next start).
  [[nodiscard]] const rigfw::Identity& identity() const { return identity_; }

 private:
  void reconfigure() {
    Config<S> c = app_.config();
    apply_params(params_, c);
    (void)app_.reconfigure(c);
  }

  rigfw::LinkAnswer reference(const uint8_t* payload, uint8_t len, bool repeat, uint8_t* reply) {
    rigfw::HipReference<S> r;
    const rigfw::Identity me = identity();
    if (!rigfw::decode(payload, len, r) || r.to.leg != me.leg || r.to.joint != me.joint)
      return rigfw::link_refusal(rigfw::Fault::bad_payload, 0);
    if (!repeat) app_.set_reference(r, io_.clock.now_us());
    return rigfw::link_data(rigfw::MessageId::hip_state, static_cast<uint8_t>(rigfw::encode(app_.state_message(me.leg), reply)));
  }

  rigfw::LinkAnswer set_identity(const uint8_t* payload, bool repeat) {
    if (repeat) return {};
    if (payload[0] >= rigfw::leg_bus_count || payload[1] != rigfw::hip_board) return rigfw::link_refusal(rigfw::Fault::bad_payload, 0);
    if (rigfw::board_active(app_.state())) return rigfw::link_refusal(rigfw::Fault::refused_in_state, static_cast<uint8_t>(app_.state()));
    (void)params_.assign(Param::leg, float(payload[0]));
    const righal::FlashResult r = params_.save(flash_);
    return r == righal::FlashResult::ok ? rigfw::LinkAnswer{} : rigfw::link_refusal(rigfw::Fault::flash_failed, static_cast<uint8_t>(r));
  }

  rigfw::LinkAnswer calibrate(uint8_t which, bool repeat, uint8_t* reply) {
    if (which != 0 && which != static_cast<uint8_t>(rigfw::EncoderChoice::both)) return rigfw::link_refusal(rigfw::Fault::bad_payload, 0);
    if (!repeat) {
      if (rigfw::board_active(app_.state())) return rigfw::link_refusal(rigfw::Fault::refused_in_state, static_cast<uint8_t>(app_.state()));
      uint32_t counts = 0;
      if (!io_.hip_encoder.read(counts)) return rigfw::link_refusal(rigfw::Fault::calibration_failed, 0);
      if (params_.assign(Param::hip_zero_counts, float(counts)) != rigfw::Fault::none) return rigfw::link_refusal(rigfw::Fault::calibration_failed, 0);
      reconfigure();
    }
    const size_t n = rigfw::put_encoder_offsets(reply, param(params_, Param::hip_zero_counts), 0.0f);
    return rigfw::link_data(rigfw::MessageId::encoder_offsets, static_cast<uint8_t>(n));
  }

  App<S>& app_;
  Io<S>& io_;
  ParamStore& params_;
  righal::Flash& flash_;
  rigfw::LegBoardParts<param_count> parts_;
  rigfw::Identity identity_;
};

} // namespace hip
