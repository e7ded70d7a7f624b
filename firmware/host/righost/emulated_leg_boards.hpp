#pragma once
// A leg's boards as they run on the robot, emulated on the host: each its own app, link handler,
// flash and microsecond clock, on one line of an emulated leg bus (righost/half_duplex_bus.hpp).
// The owner sets the factory parameters (params) after construction and then boots the board;
// sim-run wheel-leg --serve (lib/src/sim/wheel_leg_robot.cpp) and the bus tests both use them.
#include <cstdint>
#include <optional>

#include "hip/hip_link.hpp"
#include "joint/joint_link.hpp"
#include "rigfw/link_port.hpp"
#include "righost/emulated_samd21_flash.hpp"
#include "righost/hip_host.hpp"
#include "righost/joint_host.hpp"
#include "righost/sodium_verifier.hpp"

namespace righost {

//! A board's clock in microseconds, set by its owner.
struct UsClock final : righal::Clock {
  std::uint32_t us = 0;
  std::uint32_t now_us() override { return us; }
  std::uint32_t now_ms() override { return us / 1000u; }
};

//! Joint `j` (1 or 2) of leg `leg`: the spring joint's board (firmware/joint).
template <class S>
struct EmulatedJointBoard {
  UsClock clock;
  JointHost<S> host;
  joint::Io<S> io{clock, host.serial, host.motor, host.link_encoder, host.motor_encoder, host.end_switches};
  EmulatedSamd21Flash flash;
  joint::ParamStore params = joint::make_param_store(joint::param_places(rigfw::joint_ota_layout));
  SodiumVerifier verifier;
  std::optional<rigfw::OtaTransfer> ota;
  std::optional<joint::App<S>> app;
  std::optional<joint::JointLink<S>> link;
  std::optional<rigfw::LinkPort> port;
  righal::Serial* line = nullptr;
  rigfw::OtaVersion firmware{1, 0, 0};

  //! Its identity in its parameters; not booted yet.
  EmulatedJointBoard(righal::Serial& bus_line, std::uint8_t leg, std::uint8_t j) : line(&bus_line) {
    (void)params.assign(joint::Param::leg, leg);
    (void)params.assign(joint::Param::joint, j);
  }
  //! A (re)start: RAM gone, parameters as they were, `session` its link's new session.
  void boot(std::uint16_t session) {
    joint::Config<S> c;
    joint::apply_params(params, c);
    app.emplace(c);
    ota.emplace(rigfw::joint_ota_layout);
    link.emplace(*app, io, params, flash, *ota, verifier, firmware);
    port.emplace(joint::link_address(params), session);
  }
  //! Its main loop at clock reading `now_us`: the bus line, then the app.
  void run(std::uint32_t now_us) {
    clock.us = now_us;
    port->poll(*line, *link);
    app->tick(io);
  }
  [[nodiscard]] bool motor_on() const { return host.motor.enable; }
};

//! Leg `leg`'s hip/wheel board (firmware/hip).
template <class S>
struct EmulatedHipBoard {
  UsClock clock;
  HipHost<S> host;
  hip::Io<S> io{clock, host.hip_motor, host.wheel_motor, host.hip_encoder, host.wheel_encoder};
  EmulatedSamd21Flash flash;
  hip::ParamStore params = hip::make_param_store(0x3F100, 0x3F200);
  SodiumVerifier verifier;
  rigfw::OtaTransfer ota{rigfw::joint_ota_layout};
  std::optional<hip::App<S>> app;
  std::optional<hip::HipLink<S>> link;
  std::optional<rigfw::LinkPort> port;
  righal::Serial* line = nullptr;
  rigfw::OtaVersion firmware{1, 0, 0};

  EmulatedHipBoard(righal::Serial& bus_line, std::uint8_t leg) : line(&bus_line) { (void)params.assign(hip::Param::leg, leg); }
  void boot(std::uint16_t session) {
    hip::Config<S> c;
    hip::apply_params(params, c);
    app.emplace(c);
    link.emplace(*app, io, params, flash, ota, verifier, firmware);
    port.emplace(hip::link_address(params), session);
  }
  void run(std::uint32_t now_us) {
    clock.us = now_us;
    port->poll(*line, *link);
    app->tick(io);
  }
  [[nodiscard]] bool motor_on() const { return host.hip_motor.enable || host.wheel_motor.enable; }
};

} // namespace righost
