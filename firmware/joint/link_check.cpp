// The joint app built for the board's CPU as a test (firmware/CMakeLists.txt): App<float> and its
// leg bus end (its parameters, JointLink, LinkPort) on a hal whose methods only touch volatile
// memory, so the linker must resolve everything the portable code needs without a heap,
// exceptions or RTTI. A link check, not a board port: the Nano 33 IoT's
// drivers (AS5048B over I2C, the DRV8871's PWM pins, the reed switches' inputs) would implement
// the same righal interfaces.
#include "joint/joint_app.hpp"
#include "joint/joint_link.hpp"
#include "joint/joint_params.hpp"
#include "rigfw/link_port.hpp"

namespace {

volatile uint32_t g_us = 0;
volatile uint32_t g_counts[2];
volatile bool g_switch[2];
volatile bool g_motor_enable;
volatile bool g_motor_reverse;
volatile float g_motor_duty;
volatile char g_tx;
volatile int g_rx = -1;
volatile uint8_t g_flash[1024];
volatile int g_bus_rx = -1;
volatile char g_bus_tx;

struct BoardClock final : righal::Clock {
  uint32_t now_us() override { return g_us; }
  uint32_t now_ms() override { return g_us / 1000u; }
};
struct BoardSerial final : righal::Serial {
  int read() override { return g_rx; }
  size_t write(const char* data, size_t size) override {
    if (size > 0) g_tx = data[0];
    return size > 0 ? 1u : 0u;
  }
};
// the leg bus's UART (an RS-485 transceiver's driver enabled while it sends)
// no key configured: unsigned images are taken (a board with a key would check Ed25519 here)
struct NoKeyVerifier final : righal::ImageVerifier {
  bool has_key() override { return false; }
  bool verify(const uint8_t*, uint32_t, const uint8_t*) override { return false; }
};
struct BusSerial final : righal::Serial {
  int read() override { return g_bus_rx; }
  size_t write(const char* data, size_t size) override {
    for (size_t k = 0; k < size; ++k) g_bus_tx = data[k];
    return size;
  }
};
struct BoardMotor final : righal::MotorDriver<float> {
  void set(bool enable, bool reverse, float duty) override {
    g_motor_enable = enable;
    g_motor_reverse = reverse;
    g_motor_duty = duty;
  }
};
struct BoardEncoder final : righal::AbsoluteEncoder {
  explicit BoardEncoder(int which) : which_(which) {}
  uint32_t resolution() override { return 16384u; }
  bool read(uint32_t& counts) override {
    counts = g_counts[which_] & 0x3fffu;
    return true;
  }
  int which_;
};
struct BoardFlash final : righal::Flash {
  uint32_t size() override { return sizeof(g_flash); }
  uint32_t erase_unit() override { return 256; }
  uint32_t write_unit() override { return 4; }
  righal::FlashResult erase(uint32_t offset) override {
    for (uint32_t k = 0; k < 256; ++k) g_flash[offset + k] = 0xFF;
    return righal::FlashResult::ok;
  }
  righal::FlashResult write(uint32_t offset, const uint8_t* data, uint32_t n) override {
    for (uint32_t k = 0; k < n; ++k) g_flash[offset + k] = g_flash[offset + k] & data[k];
    return righal::FlashResult::ok;
  }
  righal::FlashResult read(uint32_t offset, uint8_t* data, uint32_t n) override {
    for (uint32_t k = 0; k < n; ++k) data[k] = g_flash[offset + k];
    return righal::FlashResult::ok;
  }
};
struct BoardSwitches final : righal::EndSwitches {
  righal::EndSwitchReading read() override { return {g_switch[0], g_switch[1]}; }
};

} // namespace

int main() {
  static BoardClock clock;
  static BoardSerial serial;
  static BoardMotor motor;
  static BoardEncoder link(0), motor_side(1);
  static BoardSwitches switches;
  static joint::Io<float> io{clock, serial, motor, link, motor_side, switches};
  static BoardFlash flash;
  static BusSerial bus;
  // the board's parameters (the description's defaults on a new board), its app and its bus end
  static const joint::ParamPlaces places{256, 512, 0};
  static joint::ParamStore params = joint::make_param_store(places);
  (void)joint::load_params(params, flash, places);
  static joint::Config<float> config;
  joint::apply_params(params, config);
  static joint::App<float> app(config);
  static NoKeyVerifier verifier;
  static rigfw::OtaTransfer ota(rigfw::joint_ota_layout);
  static joint::JointLink<float> bus_link(app, io, params, flash, ota, verifier, rigfw::OtaVersion{1, 0, 0});
  static rigfw::LinkPort port(joint::link_address(params), static_cast<uint16_t>(g_counts[0] | 1u));
  for (;;) {
    port.poll(bus, bus_link);
    app.tick(io);
    g_us = g_us + 100u;
  }
}
