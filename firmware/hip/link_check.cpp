// The hip/wheel board app built for the board's CPU as a test (firmware/CMakeLists.txt): App<float>
// and its leg bus end (its parameters, HipLink, LinkPort) on a hal whose methods only touch
// volatile memory, so the linker must resolve everything the
// portable code needs without a heap, exceptions or RTTI. A link check, not a board port: the Nano
// 33 IoT's drivers (the hip's absolute encoder, the wheel's quadrature counter, two H-bridges)
// would implement the same interfaces.
#include "hip/hip_app.hpp"
#include "hip/hip_link.hpp"
#include "hip/hip_params.hpp"
#include "rigfw/link_port.hpp"

namespace {

volatile uint32_t g_us = 0;
volatile uint32_t g_hip_counts;
volatile int32_t g_wheel_count;
volatile bool g_enable[2];
volatile bool g_reverse[2];
volatile float g_duty[2];
volatile uint8_t g_flash[768];
volatile int g_bus_rx = -1;
volatile char g_bus_tx;

struct BoardClock final : righal::Clock {
  uint32_t now_us() override { return g_us; }
  uint32_t now_ms() override { return g_us / 1000u; }
};
struct BoardMotor final : righal::MotorDriver<float> {
  explicit BoardMotor(int which) : which_(which) {}
  void set(bool enable, bool reverse, float duty) override {
    g_enable[which_] = enable;
    g_reverse[which_] = reverse;
    g_duty[which_] = duty;
  }
  int which_;
};
struct BoardHipEncoder final : righal::AbsoluteEncoder {
  uint32_t resolution() override { return 16384u; }
  bool read(uint32_t& counts) override {
    counts = g_hip_counts & 0x3fffu;
    return true;
  }
};
struct BoardWheelEncoder final : righal::WheelEncoder {
  bool read(int32_t& count) override {
    count = g_wheel_count;
    return true;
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
// the parameter rows of the SAMD21's flash (rows of 256 bytes)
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

} // namespace

int main() {
  static BoardClock clock;
  static BoardMotor hip_motor(0), wheel_motor(1);
  static BoardHipEncoder hip_encoder;
  static BoardWheelEncoder wheel_encoder;
  static hip::Io<float> io{clock, hip_motor, wheel_motor, hip_encoder, wheel_encoder};
  static BoardFlash flash;
  static BusSerial bus;
  // the board's parameters (the description's defaults on a new board), its app and its bus end
  static hip::ParamStore params = hip::make_param_store(256, 512);
  (void)params.load(flash);
  static hip::Config<float> config;
  hip::apply_params(params, config);
  static hip::App<float> app(config);
  static NoKeyVerifier verifier;
  static rigfw::OtaTransfer ota(rigfw::joint_ota_layout);
  static hip::HipLink<float> bus_link(app, io, params, flash, ota, verifier, rigfw::OtaVersion{1, 0, 0});
  static rigfw::LinkPort port(hip::link_address(params), static_cast<uint16_t>(g_hip_counts | 1u));
  for (;;) {
    port.poll(bus, bus_link);
    app.tick(io);
    g_us = g_us + 1000u;
  }
}
