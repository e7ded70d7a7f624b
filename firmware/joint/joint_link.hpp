#pragma once
// The joint board on its leg bus (paper sections 2.2-2.3): what it does with each request the
// link's answering end admits (rigfw/link_endpoint.hpp), over the app, its parameters and its
// flash. Ping, keep-alive, identity_get, the parameters and the update as every leg board
// (rigfw/leg_board_link.hpp: set, save and the update's writes refused in READY and RUNNING; a
// set takes effect at once); then its own:
//   joint_reference      mode run: follow it; mode hold: hold where the last reference put it;
//                        either starts an IDLE joint (the main board sequences its joints), which
//                        enters RUNNING holding where it is and follows the next reference. Mode
//                        low_power changes nothing yet. Every reference feeds the watchdog, hold
//                        and low power included. Answered with the joint's state (the poll
//                        of the leg's schedule: reference out, state back); a reference for
//                        another joint than this board's identity is refused (bad_payload)
//   emergency_stop       EMERGENCY, the motor off at once, latched until a reset
//   reset                IDLE, the fault cleared
//   identity_set         leg 0-3, joint 1-2, saved to flash at once; the board takes it (its
//                        address, identity_get's answer) at its next start
//   encoder_calibrate    the encoders' present readings become their zeros (not while running);
//                        answered with the offsets in counts; saved with param_save
// Everything else: not_supported.
#include <stdint.h>

#include "joint/joint_app.hpp"
#include "joint/joint_params.hpp"
#include "rigfw/bus_address.hpp"
#include "rigfw/leg_board_link.hpp"
#include "rigfw/leg_message_codec.hpp"
#include "rigfw/link_endpoint.hpp"
#include "rigfw/ota_image.hpp"

namespace joint {

//! The bus address a joint's parameters give it.
inline uint8_t link_address(const ParamStore& params) {
  return rigfw::leg_board_address(static_cast<uint8_t>(param(params, Param::leg)), static_cast<uint8_t>(param(params, Param::joint)));
}

template <class S>
class JointLink final : public rigfw::LinkHandler {
 public:
  //! `firmware`: the running image's version (the boot's), for identity.
  //! `ota` and `verifier`: the board's update (its transfer over the bus, the image check).
  JointLink(App<S>& app, Io<S>& io, ParamStore& params, righal::Flash& flash, rigfw::OtaTransfer& ota, righal::ImageVerifier& verifier,
           rigfw::OtaVersion firmware)
      : app_(app), io_(io), params_(params), flash_(flash), parts_{params, flash, ota, verifier, rigfw::OtaBoard::joint},
        identity_(rigfw::make_identity(static_cast<uint8_t>(param(params, Param::leg)), static_cast<uint8_t>(param(params, Param::joint)),
                                       firmware)) {}

  rigfw::LinkAnswer handle(rigfw::MessageId id, const uint8_t* payload, uint8_t len, bool repeat, uint8_t* reply) override {
    using rigfw::MessageId;
    rigfw::LinkAnswer a;
    switch (rigfw::answer_leg_board(id, payload, len, repeat, reply, app_.state(), identity(), parts_, a)) {
      case rigfw::LegBoardAnswer::params_set: reconfigure(); return a;
      case rigfw::LegBoardAnswer::answered: return a;
      case rigfw::LegBoardAnswer::not_common: break;
    }
    switch (id) {
      case MessageId::joint_reference: return reference(payload, len, repeat, reply);
      case MessageId::emergency_stop: app_.command(io_, rigfw::BoardEvent::stop); return a;
      case MessageId::reset:
        if (!repeat) app_.command(io_, rigfw::BoardEvent::reset);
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
  [[nodiscard]] bool running() const { return rigfw::board_active(app_.state()); }

  // the app takes the parameters' values (it is not running: a set is refused then)
  void reconfigure() {
    Config<S> c = app_.config();
    apply_params(params_, c);
    (void)app_.reconfigure(c);
  }

  rigfw::LinkAnswer reference(const uint8_t* payload, uint8_t len, bool repeat, uint8_t* reply) {
    rigfw::JointReference<S> r;
    const rigfw::Identity me = identity();
    if (!rigfw::decode(payload, len, r) || r.to.leg != me.leg || r.to.joint != me.joint) return rigfw::link_refusal(rigfw::Fault::bad_payload, 0);
    // run starts an idle board; hold never does (a board restarted while the robot is stopped
    // stays IDLE, its motor off)
    if (!repeat && r.mode == rigfw::LegMode::run && app_.state() == rigfw::BoardState::idle) app_.command(io_, rigfw::BoardEvent::start);
    // run: the new target; hold and low power: none, but the main board is there (the watchdog)
    if (!repeat && r.mode == rigfw::LegMode::run) app_.set_reference(r.theta_rad, r.omega_rad_s, io_.clock.now_us());
    else if (!repeat) app_.note_reference(io_.clock.now_us());
    const rigfw::JointState<S> state = app_.state_message(me.leg, me.joint);
    return rigfw::link_data(rigfw::MessageId::joint_state, static_cast<uint8_t>(rigfw::encode(state, reply)));
  }

  rigfw::LinkAnswer set_identity(const uint8_t* payload, bool repeat) {
    if (repeat) return {};
    const uint8_t leg = payload[0], joint = payload[1];
    if (leg >= rigfw::leg_bus_count || joint < 1 || joint >= rigfw::leg_board_count) return rigfw::link_refusal(rigfw::Fault::bad_payload, 0);
    if (running()) return rigfw::link_refusal(rigfw::Fault::refused_in_state, static_cast<uint8_t>(app_.state()));
    (void)params_.assign(Param::leg, float(leg));
    (void)params_.assign(Param::joint, float(joint));
    const righal::FlashResult r = params_.save(flash_);
    return r == righal::FlashResult::ok ? rigfw::LinkAnswer{} : rigfw::link_refusal(rigfw::Fault::flash_failed, static_cast<uint8_t>(r));
  }

  rigfw::LinkAnswer calibrate(uint8_t which, bool repeat, uint8_t* reply) {
    const auto choice = static_cast<rigfw::EncoderChoice>(which);
    const bool link = choice == rigfw::EncoderChoice::link || choice == rigfw::EncoderChoice::both;
    const bool motor = choice == rigfw::EncoderChoice::motor || choice == rigfw::EncoderChoice::both;
    if (!link && !motor) return rigfw::link_refusal(rigfw::Fault::bad_payload, 0);
    if (!repeat) {
      if (running()) return rigfw::link_refusal(rigfw::Fault::refused_in_state, static_cast<uint8_t>(app_.state()));
      uint32_t link_counts = 0, motor_counts = 0;
      if (link && !io_.link_encoder.read(link_counts)) return rigfw::link_refusal(rigfw::Fault::calibration_failed, 0);
      if (motor && !io_.motor_encoder.read(motor_counts)) return rigfw::link_refusal(rigfw::Fault::calibration_failed, 1);
      // a reading the parameter's limits refuse (an encoder of more counts) fails the calibration
      if (link && params_.assign(Param::link_zero_counts, float(link_counts)) != rigfw::Fault::none)
        return rigfw::link_refusal(rigfw::Fault::calibration_failed, 0);
      if (motor && params_.assign(Param::motor_zero_counts, float(motor_counts)) != rigfw::Fault::none)
        return rigfw::link_refusal(rigfw::Fault::calibration_failed, 1);
      reconfigure();
    }
    const size_t n = rigfw::put_encoder_offsets(reply, param(params_, Param::link_zero_counts), param(params_, Param::motor_zero_counts));
    return rigfw::link_data(rigfw::MessageId::encoder_offsets, static_cast<uint8_t>(n));
  }

  App<S>& app_;
  Io<S>& io_;
  ParamStore& params_;
  righal::Flash& flash_;
  rigfw::LegBoardParts<param_count> parts_;
  rigfw::Identity identity_;
};

} // namespace joint
