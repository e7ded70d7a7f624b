#pragma once
// For the tests of the leg buses (leg_bus_test.cpp, main_board_test.cpp): a leg's boards as they
// run on the robot, each its own app, link handler, flash and microsecond clock, on a line of an
// emulated bus (righost/half_duplex_bus.hpp), stepped by the test.
#include <cstdint>
#include <optional>

#include "hip/hip_link.hpp"
#include "joint/joint_link.hpp"
#include "rigfw/link_port.hpp"
#include "righost/emulated_samd21_flash.hpp"
#include "righost/sodium_verifier.hpp"
#include "righost/hip_host.hpp"
#include "righost/joint_host.hpp"

namespace leg_bus_test {

// a board's clock in microseconds, set by the test
struct UsClock final : righal::Clock {
  std::uint32_t us = 0;
  std::uint32_t now_us() override { return us; }
  std::uint32_t now_ms() override { return us / 1000u; }
};

struct JointBoard {
  UsClock clock;
  righost::JointHost<float> host;
  joint::Io<float> io{clock, host.serial, host.motor, host.link_encoder, host.motor_encoder, host.end_switches};
  righost::EmulatedSamd21Flash flash;
  joint::ParamStore params = joint::make_param_store(joint::param_places(rigfw::joint_ota_layout));
  righost::SodiumVerifier verifier;
  std::optional<rigfw::OtaTransfer> ota;
  std::optional<joint::App<float>> app;
  std::optional<joint::JointLink<float>> link;
  std::optional<rigfw::LinkPort> port;
  righal::Serial* line = nullptr;

  JointBoard(righal::Serial& bus_line, std::uint8_t leg, std::uint8_t j) : line(&bus_line) {
    (void)params.assign(joint::Param::leg, leg);
    (void)params.assign(joint::Param::joint, j);
    // the upper joint's design (share/rig/joint1-lqi.json at 200 Hz), so a running joint drives its motor
    (void)params.assign(joint::Param::k_theta_j, -153.2865f);
    (void)params.assign(joint::Param::k_omega_j, 4.220591f);
    (void)params.assign(joint::Param::k_theta_m, 413.76083f);
    (void)params.assign(joint::Param::k_integral, -1010.9695f);
    boot(static_cast<std::uint16_t>(0x100u + 16u * leg + j));
  }
  // a (re)start: RAM gone, parameters as they were
  void boot(std::uint16_t session) {
    joint::Config<float> c;
    joint::apply_params(params, c);
    app.emplace(c);
    ota.emplace(rigfw::joint_ota_layout);
    link.emplace(*app, io, params, flash, *ota, verifier, rigfw::OtaVersion{1, 0, 0});
    port.emplace(joint::link_address(params), session);
  }
  void run(std::uint32_t now_us) {
    clock.us = now_us;
    port->poll(*line, *link);
    app->tick(io);
  }
  [[nodiscard]] bool motor_on() const { return host.motor.enable; }
};

struct HipBoard {
  UsClock clock;
  righost::HipHost<float> host;
  hip::Io<float> io{clock, host.hip_motor, host.wheel_motor, host.hip_encoder, host.wheel_encoder};
  righost::EmulatedSamd21Flash flash;
  hip::ParamStore params = hip::make_param_store(0x3F100, 0x3F200);
  righost::SodiumVerifier verifier;
  rigfw::OtaTransfer ota{rigfw::joint_ota_layout};
  std::optional<hip::App<float>> app;
  std::optional<hip::HipLink<float>> link;
  std::optional<rigfw::LinkPort> port;
  righal::Serial* line = nullptr;

  HipBoard(righal::Serial& bus_line, std::uint8_t leg) : line(&bus_line) {
    (void)params.assign(hip::Param::leg, leg);
    hip::Config<float> c;
    hip::apply_params(params, c);
    app.emplace(c);
    link.emplace(*app, io, params, flash, ota, verifier, rigfw::OtaVersion{1, 0, 0});
    port.emplace(hip::link_address(params), static_cast<std::uint16_t>(0x200u + leg));
  }
  void run(std::uint32_t now_us) {
    clock.us = now_us;
    port->poll(*line, *link);
    app->tick(io);
  }
  [[nodiscard]] bool motor_on() const { return host.hip_motor.enable || host.wheel_motor.enable; }
};

} // namespace leg_bus_test
