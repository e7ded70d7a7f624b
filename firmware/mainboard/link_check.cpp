// The main board app built for the board's CPU as a test (firmware/CMakeLists.txt): App<float> fed
// leg states from volatile memory and writing its references there, so the linker must resolve
// everything the portable code needs without a heap, exceptions or RTTI. A link check, not a board
// port: the Teensy 4.1's four leg buses would carry the same messages (rigfw/leg_messages.hpp).
// The links are in the image too: the answering end on the host's link (bytes from volatile
// memory through a frame decoder; a ping echoed, the emergency stop and reset applied to the app)
// and the masters of the four leg buses (mainboard/leg_bus_master.hpp), which carry the app's
// references out and its legs' states back.
#include "mainboard/leg_bus_master.hpp"
#include "mainboard/mainboard_app.hpp"
#include "rigfw/frame_decoder.hpp"
#include "rigfw/link_endpoint.hpp"

namespace {

volatile float g_hip_rad[4];
volatile float g_wheel_rad_s[4];
volatile uint8_t g_fault[4];
volatile float g_hip_ref[4];
volatile float g_wheel_ref[4];
volatile float g_joint_ref[4][2];
volatile uint8_t g_path;
volatile bool g_pose_given;
volatile float g_pose[3];

// tick called through a pointer, so that it stays a function of its own in the image (the check
// looks for it) rather than being inlined into main
using Tick = void (mainboard::App<float>::*)(const rigfw::LegState<float> (&)[4], const rigfw::PlanarPose<float>*,
                                             rigfw::LegReference<float> (&)[4]);
Tick volatile g_tick = &mainboard::App<float>::tick;

volatile int g_host_rx = -1;
volatile uint8_t g_host_tx;
volatile int g_leg_rx[4] = {-1, -1, -1, -1};
volatile uint8_t g_leg_tx[4];
volatile uint32_t g_us;

// leg bus l's UART (an RS-485 transceiver's driver enabled while it sends)
struct LegLine final : righal::Serial {
  explicit LegLine(int l) : leg(l) {}
  int leg;
  int read() override { return g_leg_rx[leg]; }
  size_t write(const char* data, size_t size) override {
    for (size_t k = 0; k < size; ++k) g_leg_tx[leg] = static_cast<uint8_t>(data[k]);
    return size;
  }
};

void transmit(volatile uint8_t& port, const uint8_t* bytes, size_t n) {
  for (size_t k = 0; k < n; ++k) port = bytes[k];
}

// the host's requests, as the main board answers them
struct HostLink final : rigfw::LinkHandler {
  explicit HostLink(mainboard::App<float>& a) : app(a) {}
  mainboard::App<float>& app;
  rigfw::LinkAnswer handle(rigfw::MessageId id, const uint8_t* payload, uint8_t len, bool repeat, uint8_t* reply) override {
    rigfw::LinkAnswer a;
    switch (id) {
      case rigfw::MessageId::ping:
        for (uint8_t k = 0; k < len; ++k) reply[k] = payload[k];
        a.reply_id = rigfw::MessageId::pong;
        a.reply_len = len;
        break;
      case rigfw::MessageId::emergency_stop: app.stop(); break;
      case rigfw::MessageId::reset:
        if (!repeat) app.reset();
        break;
      case rigfw::MessageId::keep_alive: break;
      default: a.fault = rigfw::Fault::not_supported;
    }
    return a;
  }
};

} // namespace

int main() {
  static mainboard::Config<float> config;
  static mainboard::App<float> app(config);
  static rigfw::LegState<float> legs[4];
  static rigfw::LegReference<float> refs[4];
  if (g_path == 1) (void)app.start_line({0.0f, 0.0f}, {4.0f, 1.0f});
  else if (g_path == 2) (void)app.start_arc({0.0f, 0.0f}, {0.75f, -0.2077f}, {2.0f, 0.5f});
  else app.start_twist({0.3f, 0.0f, 0.1f});
  static HostLink host_handler(app);
  static rigfw::LinkEndpoint host_link(rigfw::main_board_address, 1);
  static rigfw::FrameDecoder host_rx;
  static LegLine lines[4] = {LegLine(0), LegLine(1), LegLine(2), LegLine(3)};
  static mainboard::LegBusMaster<float> buses[4] = {{0, {}, 1}, {1, {}, 1}, {2, {}, 1}, {3, {}, 1}};
  static uint8_t wire[rigfw::max_wire_bytes];
  static uint32_t last_tick_us = 0;
  for (;;) {
    for (int c = g_host_rx; c >= 0; c = g_host_rx)
      if (host_rx.push(static_cast<uint8_t>(c)) == rigfw::FrameStatus::ok) {
        const rigfw::LinkReceipt r = host_link.receive(host_rx.header(), host_rx.payload(), host_handler, wire);
        transmit(g_host_tx, wire, r.reply_bytes);
        if (host_rx.header().msg_id == static_cast<uint8_t>(rigfw::MessageId::emergency_stop))
          for (auto& b : buses) b.emergency_stop();
      }
    for (int l = 0; l < 4; ++l) buses[l].poll(g_us, lines[l]);
    // the app's tick every 40 ms: the legs' states in, the references out to the buses
    if (g_us - last_tick_us < 40000u) continue;
    last_tick_us = g_us;
    for (int l = 0; l < 4; ++l) {
      legs[l] = buses[l].states();
      legs[l].hip.hip_rad = g_hip_rad[l];
      legs[l].hip.wheel_rad_s = g_wheel_rad_s[l];
      legs[l].joint[0].fault = static_cast<rigfw::LegFault>(g_fault[l]);
    }
    // the pose from odometry, or one measured
    const rigfw::PlanarPose<float> pose{g_pose[0], g_pose[1], g_pose[2]};
    (app.*g_tick)(legs, g_pose_given ? &pose : nullptr, refs);
    for (int l = 0; l < 4; ++l) {
      buses[l].set_references(refs[l]);
      g_hip_ref[l] = refs[l].hip.hip_rad;
      g_wheel_ref[l] = refs[l].hip.wheel_rad_s;
      for (int j = 0; j < 2; ++j) g_joint_ref[l][j] = refs[l].joint[j].theta_rad;
    }
  }
}
