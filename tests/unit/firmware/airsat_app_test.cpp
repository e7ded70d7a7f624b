// The Airsat app on the host hal: commands, countdown, actuators only while RUNNING.
#include <doctest/doctest.h>

#include "airsat/airsat_app.hpp"
#include "righost/airsat_host.hpp"

namespace {

struct Line final : righost::Trajectory<double>::Source {
  double end_s = 1.0;
  bool at(double t, double (&s)[6]) override {
    for (double& v : s) v = 0;
    s[0] = 0.1 * t; // x_ref moves away: the +x valve must open
    s[3] = 0.1;
    return t <= end_s;
  }
};

// the board on the host hal, its clock advanced by the 10 ms period after each tick
struct Rig {
  righost::AirsatHost<double> host;
  righost::Serial& serial = host.serial;
  righost::Valves<double>& valves = host.valves;
  righost::MotorDriver<double>& motor = host.motor;
  Line line;
  airsat::App<double> app;
  explicit Rig(const airsat::Config<double>& c) : app(c) { host.trajectory.source = &line; }
  void ticks(int n) {
    for (int k = 0; k < n; ++k) {
      app.tick(host.io);
      host.clock.now += 10;
    }
  }
};

airsat::Config<double> config() {
  airsat::Config<double> c;
  c.gains.K_state[0][0] = 10;
  c.gains.K_state[0][3] = 50;
  return c;
}

} // namespace

TEST_CASE("start, 3 s countdown, running with valves, complete, idle") {
  Rig r(config());
  r.ticks(5);
  CHECK(r.app.state() == rigfw::BoardState::idle);
  r.serial.send_line("start");
  r.ticks(1);
  CHECK(r.app.state() == rigfw::BoardState::ready);
  r.ticks(299);
  CHECK(r.app.state() == rigfw::BoardState::ready);
  CHECK(r.valves.duty[0] == 0.0);
  r.ticks(1);
  CHECK(r.app.state() == rigfw::BoardState::running);
  r.ticks(20);
  CHECK(r.valves.duty[rigfw::valve_plus_x] > 0.0);
  CHECK(r.valves.duty[rigfw::valve_minus_x] == 0.0);
  CHECK(r.motor.enable);
  r.ticks(100); // past the 1 s trajectory
  CHECK(r.app.state() == rigfw::BoardState::idle);
  CHECK(r.valves.duty[rigfw::valve_plus_x] == 0.0);
  CHECK_FALSE(r.motor.enable);
  CHECK(r.serial.sent == "state ready\nstate running\nstate complete\nstate idle\n");
}

TEST_CASE("stop while running shuts every actuator and latches") {
  Rig r(config());
  r.serial.send_line("start");
  r.ticks(320);
  REQUIRE(r.app.state() == rigfw::BoardState::running);
  REQUIRE(r.valves.duty[rigfw::valve_plus_x] > 0.0);
  r.serial.send_line("stop");
  r.ticks(1);
  CHECK(r.app.state() == rigfw::BoardState::emergency);
  CHECK(r.valves.duty[rigfw::valve_plus_x] == 0.0);
  CHECK_FALSE(r.motor.enable);
  r.serial.send_line("start");
  r.ticks(400);
  CHECK(r.app.state() == rigfw::BoardState::emergency);
  r.serial.send_line("reset");
  r.ticks(1);
  CHECK(r.app.state() == rigfw::BoardState::idle);
}

TEST_CASE("the run's time is its tick count times the period, also after many ticks") {
  // the trajectory asks for t; the board's t must be k * period exactly (a running sum of 0.01
  // drifts: after 9696 ticks it reads 96.9600000000127, and a reference's last sample may be
  // skipped or not depending on rounding)
  Rig r(config());
  r.line.end_s = 200.0;
  r.serial.send_line("start");
  r.ticks(301);
  REQUIRE(r.app.state() == rigfw::BoardState::running);
  for (int k = 1; k <= 9696; ++k) {
    r.ticks(1);
    REQUIRE(r.app.telemetry().run_ticks == static_cast<uint32_t>(k + 1));
  }
  CHECK(r.app.telemetry().t_run_s == 9697 * 0.01);
  CHECK(r.app.telemetry().t_run_s == 96.97);
}
