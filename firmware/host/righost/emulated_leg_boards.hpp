#pragma once
// A leg's boards as they run on the robot, emulated on the host: each its own app, link handler,
// flash and microsecond clock, on one line of an emulated leg bus (righost/half_duplex_bus.hpp).
// The owner sets the factory parameters (params) after construction and then boots the board;
// sim-run wheel-leg --serve (lib/src/sim/wheel_leg_robot.cpp) and the bus tests both use them.
//
// Each board is what its flash says (doc/design.md, OTA): the factory programs an image of
// version 1.0.0 into the primary slot (the payload opaque bytes: the board runs this host build
// whatever the slot holds), and every boot runs the bootloader (rigfw/boot_loader.hpp), which
// carries an update on and names the version that runs. An image booted on trial runs the
// self-test (rigfw/ota_self_test.hpp); `self_test_fails`, the emulator's flag, names the versions
// whose sensors do not answer, so that their test fails. The flash stalls the CPU as the SAMD21's
// does: while it is busy (a row erased, a page written, the bootloader's swap) the board neither
// runs nor answers, and an answer written before the stall leaves when it ends. ota_reboot
// restarts the board once its answer is out. Its WiFi is a real TCP client on the host
// (righost/host_tcp_client.hpp), through which ota_fetch has it fetch an image by HTTP ranges.
#include <cstdint>
#include <cstring>
#include <functional>
#include <optional>
#include <string>

#include "hip/hip_link.hpp"
#include "joint/joint_link.hpp"
#include "rigfw/boot_loader.hpp"
#include "rigfw/link_port.hpp"
#include "rigfw/ota_fetch.hpp"
#include "rigfw/ota_image.hpp"
#include "rigfw/sha256.hpp"
#include "righost/emulated_samd21_flash.hpp"
#include "righost/hip_host.hpp"
#include "righost/host_tcp_client.hpp"
#include "righost/joint_host.hpp"
#include "righost/sodium_verifier.hpp"

namespace righost {

//! A board's clock in microseconds, set by its owner.
struct UsClock final : righal::Clock {
  std::uint32_t us = 0;
  std::uint32_t now_us() override { return us; }
  std::uint32_t now_ms() override { return us / 1000u; }
};

//! The factory's image for `board`: version 1.0.0, `payload_bytes` of seeded bytes (the emulated
//! board never runs them), unsigned.
inline std::string factory_image(rigfw::OtaBoard board, std::uint32_t payload_bytes = 12288) {
  std::string image(rigfw::ota_header_bytes + payload_bytes, '\0');
  auto* bytes = reinterpret_cast<std::uint8_t*>(image.data());
  std::uint32_t seed = 0x5EED0000u + static_cast<std::uint32_t>(board);
  for (std::uint32_t k = 0; k < payload_bytes; ++k) bytes[rigfw::ota_header_bytes + k] = static_cast<std::uint8_t>((seed = seed * 1664525u + 1013904223u) >> 24);
  rigfw::OtaHeader h;
  h.board = board;
  h.version = {1, 0, 0};
  h.payload_bytes = payload_bytes;
  rigfw::Sha256 sha;
  sha.update(bytes + rigfw::ota_header_bytes, payload_bytes);
  sha.finish(h.sha256);
  rigfw::encode_ota_header(h, bytes);
  return image;
}

//! A board's line as its CPU drives it: what the board writes is held while the flash stalls the
//! CPU, and goes to the bus once it ends.
struct HeldLine final : righal::Serial {
  righal::Serial* bus = nullptr;
  std::string held;
  int read() override { return bus->read(); }
  std::size_t write(const char* data, std::size_t size) override {
    held.append(data, size);
    return size;
  }
  //! What is held, to the bus (what it does not take stays).
  void release() {
    if (held.empty()) return;
    held.erase(0, bus->write(held.data(), held.size()));
  }
};

//! What every emulated leg board does the same way: its flash with the bootloader and the update,
//! its clock, its line, the CPU's stalls and its restarts.
struct EmulatedLegBoardCore {
  UsClock clock;
  EmulatedSamd21Flash flash;
  SodiumVerifier verifier;
  HeldLine line;
  std::optional<rigfw::OtaTransfer> ota;
  std::optional<rigfw::LinkPort> port;
  HostTcpClient wifi{clock};
  rigfw::OtaFetch fetch; //!< this boot's fetch over WiFi
  rigfw::OtaBoard board;
  rigfw::OtaVersion firmware{1, 0, 0}; //!< the version running, as the last boot named it
  rigfw::BootResult last_boot;
  std::uint32_t boots = 0;
  //! The emulator's flag: the versions whose self-test fails (their sensors do not answer).
  std::function<bool(const rigfw::OtaVersion&)> self_test_fails;

  EmulatedLegBoardCore(righal::Serial& bus_line, rigfw::OtaBoard type) : board(type) {
    line.bus = &bus_line;
    const std::string image = factory_image(type);
    std::memcpy(flash.memory.data() + rigfw::joint_ota_layout.primary, image.data(), image.size());
  }

  //! The bootloader's run at a (re)start; false when the primary slot holds no image to run (the
  //! board stays in its bootloader, off the bus). RAM is gone: the update starts afresh.
  bool boot_loader() {
    const std::uint64_t stalled = flash.stalled_us;
    last_boot = rigfw::boot(flash, rigfw::joint_ota_layout, board, verifier);
    ++boots;
    // the swap's rows stall the CPU: the board starts when they are done
    stall(flash.stalled_us - stalled);
    ota.emplace(rigfw::joint_ota_layout);
    wifi.close();
    fetch = rigfw::OtaFetch{};
    ota->attach_fetch(&fetch);
    port.reset();
    line.held.clear();
    if (last_boot.outcome != rigfw::BootOutcome::run_confirmed && last_boot.outcome != rigfw::BootOutcome::run_trial) return false;
    firmware = last_boot.header.version;
    rigfw::BootState s;
    (void)rigfw::read_boot_state(flash, rigfw::joint_ota_layout, s);
    ota->self_test() = rigfw::OtaSelfTest(last_boot.outcome == rigfw::BootOutcome::run_trial, false, 200, s.host_confirms);
    return true;
  }
  [[nodiscard]] bool sensors_answer() const { return !(self_test_fails && self_test_fails(firmware)); }
  //! The fetch's pass of the board's loop (a WiFi update under way), the board `active` or not.
  void poll_fetch(bool active) { fetch.poll(wifi, *ota, flash, board, verifier, clock.us / 1000u, active); }
  //! True while a fetch over WiFi is under way.
  [[nodiscard]] bool fetching() const {
    return fetch.report().state == rigfw::OtaFetchState::connecting || fetch.report().state == rigfw::OtaFetchState::fetching;
  }
  //! True while the flash keeps the CPU waiting at clock reading `now_us`.
  [[nodiscard]] bool stalled(std::uint32_t now_us) const { return static_cast<std::int32_t>(now_us - busy_until_us_) < 0; }
  //! The flash's stall since the last look, from `now_us` on.
  void note_stall(std::uint32_t now_us) {
    const std::uint64_t d = flash.stalled_us - seen_stall_us_;
    seen_stall_us_ = flash.stalled_us;
    if (d > 0) busy_until_us_ = now_us + static_cast<std::uint32_t>(d);
  }
  //! A board's main loop at clock reading `now_us`, as every leg board runs it: nothing while the
  //! flash stalls it; the answer it held, out; a reboot asked for once that is out; the bus line;
  //! the app and its self-test; the fetch over WiFi; the flash's new stall, from now on.
  template <class Board>
  static void main_loop(Board& b, std::uint32_t now_us, std::uint16_t session) {
    if (!b.app || b.stalled(now_us)) return;
    b.clock.us = now_us;
    b.line.release();
    if (b.ota->reboot_requested() && b.line.held.empty()) return b.boot(session);
    b.port->poll(b.line, *b.link);
    if (b.app->tick(b.io)) (void)b.ota->self_test().step(b.app->telemetry(), b.ota->stager(), b.flash);
    b.poll_fetch(rigfw::board_active(b.app->state()));
    b.note_stall(now_us);
    if (!b.stalled(now_us)) b.line.release();
  }
  //! A session for this boot's link: never 0, and another at each boot.
  [[nodiscard]] std::uint16_t session(std::uint16_t base) const {
    const auto s = static_cast<std::uint16_t>(base + 0x1000u * boots);
    return s == 0 ? std::uint16_t{1} : s;
  }

 private:
  void stall(std::uint64_t us) {
    seen_stall_us_ = flash.stalled_us;
    busy_until_us_ = clock.us + static_cast<std::uint32_t>(us);
  }
  std::uint32_t busy_until_us_ = 0;
  std::uint64_t seen_stall_us_ = 0;
};

//! Joint `j` (1 or 2) of leg `leg`: the spring joint's board (firmware/joint).
template <class S>
struct EmulatedJointBoard : EmulatedLegBoardCore {
  JointHost<S> host;
  joint::Io<S> io{clock, host.serial, host.motor, host.link_encoder, host.motor_encoder, host.end_switches};
  joint::ParamStore params = joint::make_param_store(joint::param_places(rigfw::joint_ota_layout));
  std::optional<joint::App<S>> app;
  std::optional<joint::JointLink<S>> link;

  //! Its identity in its parameters; not booted yet.
  EmulatedJointBoard(righal::Serial& bus_line, std::uint8_t leg, std::uint8_t j) : EmulatedLegBoardCore(bus_line, rigfw::OtaBoard::joint) {
    (void)params.assign(joint::Param::leg, leg);
    (void)params.assign(joint::Param::joint, j);
  }
  //! A (re)start: the bootloader, then the app; RAM gone, parameters as they were; `session`
  //! its link's (the first boot's; later boots derive theirs).
  void boot(std::uint16_t session) {
    session_base_ = session;
    app.reset();
    if (!boot_loader()) return;
    host.link_encoder.answers = host.motor_encoder.answers = sensors_answer();
    joint::Config<S> c;
    joint::apply_params(params, c);
    app.emplace(c);
    link.emplace(*app, io, params, flash, *ota, verifier, firmware);
    port.emplace(joint::link_address(params), this->session(session));
  }
  //! Its main loop at clock reading `now_us` (EmulatedLegBoardCore::main_loop).
  void run(std::uint32_t now_us) { main_loop(*this, now_us, session_base_); }
  [[nodiscard]] bool motor_on() const { return host.motor.enable; }

 private:
  std::uint16_t session_base_ = 1;
};

//! Leg `leg`'s hip/wheel board (firmware/hip).
template <class S>
struct EmulatedHipBoard : EmulatedLegBoardCore {
  HipHost<S> host;
  hip::Io<S> io{clock, host.hip_motor, host.wheel_motor, host.hip_encoder, host.wheel_encoder};
  hip::ParamStore params = hip::make_param_store(0x3F100, 0x3F200);
  std::optional<hip::App<S>> app;
  std::optional<hip::HipLink<S>> link;

  EmulatedHipBoard(righal::Serial& bus_line, std::uint8_t leg) : EmulatedLegBoardCore(bus_line, rigfw::OtaBoard::hip) {
    (void)params.assign(hip::Param::leg, leg);
  }
  void boot(std::uint16_t session) {
    session_base_ = session;
    app.reset();
    if (!boot_loader()) return;
    host.hip_encoder.answers = sensors_answer();
    hip::Config<S> c;
    hip::apply_params(params, c);
    app.emplace(c);
    link.emplace(*app, io, params, flash, *ota, verifier, firmware);
    port.emplace(hip::link_address(params), this->session(session));
  }
  void run(std::uint32_t now_us) { main_loop(*this, now_us, session_base_); }
  [[nodiscard]] bool motor_on() const { return host.hip_motor.enable || host.wheel_motor.enable; }

 private:
  std::uint16_t session_base_ = 1;
};

} // namespace righost
