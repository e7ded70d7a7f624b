// The main board built for the board's CPU as a test (firmware/CMakeLists.txt): the whole of it
// (mainboard/main_board.hpp: the app, its answering end on the host's link with the routing and
// the host watchdog, the masters of the four leg buses) on lines and a clock in volatile memory,
// so the linker must resolve everything the portable code needs without a heap, exceptions or
// RTTI. A link check, not a board port: the Teensy 4.1's USB serial and four LPUARTs with their
// RS-485 transceivers would implement the same righal::Serial.
#include "mainboard/main_board.hpp"

namespace {

volatile uint32_t g_us;
volatile int g_host_rx = -1;
volatile uint8_t g_host_tx;
volatile int g_leg_rx[4] = {-1, -1, -1, -1};
volatile uint8_t g_leg_tx[4];
volatile uint8_t g_path;

// a UART reading from and writing to volatile bytes (the host's USB serial: line 4)
struct Line final : righal::Serial {
  explicit Line(int l) : which(l) {}
  int which;
  int read() override { return which == 4 ? g_host_rx : g_leg_rx[which]; }
  size_t write(const char* data, size_t size) override {
    for (size_t k = 0; k < size; ++k) (which == 4 ? g_host_tx : g_leg_tx[which]) = static_cast<uint8_t>(data[k]);
    return size;
  }
};

} // namespace

int main() {
  static Line host(4);
  static Line leg_lines[4] = {Line(0), Line(1), Line(2), Line(3)};
  static righal::Serial* const legs[4] = {&leg_lines[0], &leg_lines[1], &leg_lines[2], &leg_lines[3]};
  static mainboard::MainBoard<float> board(mainboard::Config<float>{}, mainboard::MainBoardConfig{}, 1, rigfw::OtaVersion{1, 0, 0});
  if (g_path == 1) (void)board.app().start_line({0.0f, 0.0f}, {4.0f, 1.0f});
  else if (g_path == 2) (void)board.app().start_arc({0.0f, 0.0f}, {0.75f, -0.2077f}, {2.0f, 0.5f});
  board.start(host);
  for (;;) board.poll(g_us, host, legs);
}
