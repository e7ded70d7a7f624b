// The Airsat app built for the board's CPU as a test (firmware/CMakeLists.txt): App<float> on a
// hal whose methods only touch volatile memory, so the linker must resolve everything the portable
// code needs without a heap, exceptions or RTTI. This is a link check, not a board port: the
// vendor drivers (Teensy, Nano) would implement the same righal interfaces.
#include "airsat/airsat_app.hpp"

namespace {

volatile uint32_t g_ticks = 0;
volatile float g_duty[4];
volatile float g_motor_duty;
volatile bool g_motor_enable;
volatile float g_sensor[12];

struct BoardClock final : righal::Clock {
  uint32_t now_us() override { return g_ticks * 10000u; }
  uint32_t now_ms() override { return g_ticks * 10u; }
};
struct BoardSerial final : righal::Serial {
  int read() override { return -1; }
  size_t write(const char*, size_t size) override { return size; }
};
struct BoardValves final : righal::Valves<float> {
  void set_duty(uint8_t channel, float duty) override { g_duty[channel & 3u] = duty; }
};
struct BoardMotor final : righal::MotorDriver<float> {
  void set(bool enable, bool, float duty) override {
    g_motor_enable = enable;
    g_motor_duty = duty;
  }
};
struct BoardImu final : righal::Imu<float> {
  bool read(righal::ImuSample<float>& s) override {
    for (int i = 0; i < 3; ++i) {
      s.gyro_rad_s[i] = g_sensor[i];
      s.accel_m_s2[i] = g_sensor[3 + i];
    }
    return true;
  }
};
struct BoardPose final : righal::PoseSource<float> {
  bool read(righal::PoseSample<float>& s) override {
    s.state = {g_sensor[6], g_sensor[7], g_sensor[8], g_sensor[9], g_sensor[10], g_sensor[11]};
    return true;
  }
};
struct BoardTrajectory final : righal::Trajectory<float> {
  bool at(float t_s, float (&state)[6]) override {
    for (float& v : state) v = 0.0f;
    return t_s < 100.0f;
  }
};

} // namespace

int main() {
  static BoardClock clock;
  static BoardSerial serial;
  static BoardValves valves;
  static BoardMotor motor;
  static BoardImu imu;
  static BoardPose pose;
  static BoardTrajectory trajectory;
  static airsat::Io<float> io{clock, serial, valves, motor, imu, pose, trajectory};
  static airsat::Config<float> config;
  config.attitude = airsat::Sensing::imu;
  static airsat::App<float> app(config);
  for (;;) {
    app.tick(io);
    g_ticks = g_ticks + 1u;
  }
}
