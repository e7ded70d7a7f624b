// The joint board app on a fake hal and a simple model of the joint (paper section 2.4, the
// model of share/rig/joint.json) integrated by semi-implicit Euler in 0.1 ms steps: it tracks a
// step at its fixed period with the voltage within 12 V, reads through the 14-bit encoders' wrap,
// and faults (motor off, code latched until a reset) on an over-extended spring and on either end
// switch.
#include <cmath>
#include <cstdint>
#include <string>

#include <doctest/doctest.h>

#include "joint/joint_app.hpp"
#include "righost/host_io.hpp"

namespace {

constexpr double two_pi = 6.283185307179586;

struct FakeClock final : righal::Clock {
  std::uint32_t us = 0;
  std::uint32_t now_us() override { return us; }
  std::uint32_t now_ms() override { return us / 1000u; }
};


struct FakeMotor final : righal::MotorDriver<double> {
  bool enable = false;
  bool reverse = false;
  double duty = 0;
  void set(bool e, bool r, double d) override {
    enable = e;
    reverse = r;
    duty = d;
  }
};

//! An AS5048: the angle as 14-bit counts from its zero reading.
struct FakeEncoder final : righal::AbsoluteEncoder {
  std::uint32_t zero = 0;
  double angle_rad = 0;
  bool answers = true;
  std::uint32_t resolution() override { return 16384; }
  bool read(std::uint32_t& counts) override {
    const auto c = static_cast<std::int64_t>(std::llround(angle_rad / two_pi * 16384.0)) + zero;
    counts = static_cast<std::uint32_t>(((c % 16384) + 16384) % 16384);
    return answers;
  }
};

struct FakeSwitches final : righal::EndSwitches {
  righal::EndSwitchReading closed;
  righal::EndSwitchReading read() override { return closed; }
};

//! The joint of share/rig/joint.json: a quasi-static motor side (no rotor inertia) through the
//! spring K and damper B to the link of inertia J; with ENABLE low the motor carries no current.
struct JointModel {
  double R = 2.466, k = 6.9632, Bv = 0.67, K = 10, B = 0.027, J = 0.003;
  double theta_j = 0, omega_j = 0, theta_m = 0;
  bool link_locked = false;
  void step(double u_V, bool driven, double dt) {
    const double spring = K * (theta_m - theta_j);
    // k (u - k w_m) / R = Bv w_m + K (theta_m - theta_j) + B (w_m - w_j), solved for w_m
    const double w_m = driven ? (k * u_V / R - spring + B * omega_j) / (k * k / R + Bv + B) : (-spring + B * omega_j) / (Bv + B);
    theta_m += w_m * dt;
    if (link_locked) return;
    omega_j += (spring + B * (w_m - omega_j)) / J * dt;
    theta_j += omega_j * dt;
  }
};

//! The gains `lqi-gains design joint1-lqi` gives (200 Hz).
joint::Config<double> config() {
  joint::Config<double> c;
  c.gains.K_state[0] = -153.28650258502537;
  c.gains.K_state[1] = 4.220590863836549;
  c.gains.K_state[2] = 413.76084078862317;
  c.gains.K_integral = -1010.9694548752411;
  return c;
}

struct Rig {
  FakeClock clock;
  righost::Serial serial; //!< lines in; what the board writes, at most `room` bytes a write
  FakeMotor motor;
  FakeEncoder link, motor_side;
  FakeSwitches switches;
  JointModel model;
  joint::Io<double> io{clock, serial, motor, link, motor_side, switches};
  joint::App<double> app;
  int control_periods = 0;
  double max_abs_u = 0, max_abs_extension = 0;
  bool saw_limit = false;
  explicit Rig(const joint::Config<double>& c) : app(c) {}

  // the main loop calls tick() every 0.1 ms; the model runs in between
  void run_ms(int ms) {
    for (int k = 0; k < ms * 10; ++k) {
      link.angle_rad = model.theta_j;
      motor_side.angle_rad = model.theta_m;
      if (app.tick(io)) {
        ++control_periods;
        const auto& t = app.telemetry();
        max_abs_u = std::fmax(max_abs_u, std::fabs(t.u_V));
        max_abs_extension = std::fmax(max_abs_extension, std::fabs(t.spring_extension_rad));
        saw_limit = saw_limit || t.limited;
        REQUIRE(motor.duty >= 0.0);
        REQUIRE(motor.duty <= 1.0);
      }
      const double u = (motor.reverse ? -1.0 : 1.0) * motor.duty * 12.0;
      model.step(u, motor.enable, 1e-4);
      clock.us += 100;
    }
  }
  void start() {
    serial.send_line("start");
    run_ms(10);
    REQUIRE(app.state() == rigfw::BoardState::running);
  }
};

} // namespace

TEST_CASE("a 0.3 rad step: tracked within 2 % in a second, at 200 Hz, the voltage limited to 12 V") {
  Rig r(config());
  r.run_ms(20);
  CHECK(r.app.state() == rigfw::BoardState::idle);
  CHECK_FALSE(r.motor.enable);
  r.start();
  CHECK(r.serial.sent == "state ready\nstate running\n");
  r.app.set_reference(0.3, 0.0);
  const int before = r.control_periods;
  r.run_ms(1000);
  CHECK(r.control_periods - before == 200); // every 5 ms of the clock, not every call
  CHECK(r.model.theta_j == doctest::Approx(0.3).epsilon(0.02));
  r.run_ms(1000);
  CHECK(r.model.theta_j == doctest::Approx(0.3).epsilon(0.002));
  CHECK(r.app.telemetry().theta_j_rad == doctest::Approx(0.3).epsilon(0.002));
  CHECK(r.max_abs_u == 12.0);
  CHECK(r.saw_limit); // the step asks for more than the supply
  CHECK(r.max_abs_extension < config().spring_extension_max_rad);
  CHECK(r.app.fault() == joint::Fault::none);
  CHECK(r.motor.enable);
}

TEST_CASE("the telemetry's integrator is the law's: z += T (theta_ref - theta_j) each period, held while limited") {
  Rig r(config());
  r.start();
  CHECK(r.app.telemetry().integral_rad_s == 0.0);
  const double ref = r.app.telemetry().theta_j_rad + 0.002;
  r.app.set_reference(ref, 0.0);
  int unlimited = 0;
  for (int k = 0; k < 40; ++k) {
    const double z = r.app.telemetry().integral_rad_s;
    const int periods = r.control_periods;
    r.run_ms(5);
    REQUIRE(r.control_periods == periods + 1);
    const auto& t = r.app.telemetry();
    if (t.limited) {
      CHECK(t.integral_rad_s == z);
    } else {
      ++unlimited;
      CHECK(t.integral_rad_s == doctest::Approx(z + 0.005 * (ref - t.theta_j_rad)).epsilon(1e-12));
    }
  }
  CHECK(unlimited > 30);
  CHECK(r.app.telemetry().integral_rad_s != 0.0);
}

TEST_CASE("entering RUNNING holds the link where it is") {
  Rig r(config());
  r.model.theta_j = r.model.theta_m = -0.2;
  r.run_ms(10);
  r.start();
  r.run_ms(500);
  CHECK(r.model.theta_j == doctest::Approx(-0.2).epsilon(0.01));
  CHECK(r.app.telemetry().theta_ref_rad == doctest::Approx(-0.2).epsilon(1e-3));
}

TEST_CASE("references that stop: the joint holds where it is within its timeout plus one period, and resumes") {
  joint::Config<double> c = config();
  c.reference_timeout_us = 100000; // 100 ms: 2.5 of the main board's 40 ms periods
  Rig r(c);
  r.start();
  // references every 40 ms for half a second: the watchdog never fires
  for (int k = 0; k < 12; ++k) {
    r.app.set_reference(0.2, 0.0);
    r.run_ms(40);
  }
  CHECK_FALSE(r.app.telemetry().reference_timed_out);
  // a ramp whose references stop mid-way: the last arrives at t_last
  for (int k = 1; k <= 5; ++k) {
    r.app.set_reference(0.2 + 0.05 * k, 0.5);
    r.run_ms(40);
  }
  const std::uint32_t t_last = r.clock.us - 40000;
  const std::string before = r.serial.sent;
  std::uint32_t fired_us = 0;
  double theta_at_fire = 0;
  for (int step = 0; step < 3000 && fired_us == 0; ++step) {
    r.run_ms(1);
    if (r.app.telemetry().reference_timed_out) fired_us = r.clock.us, theta_at_fire = r.app.telemetry().theta_j_rad;
  }
  REQUIRE(fired_us != 0);
  // fired in the first 5 ms period past 100 ms after the last reference (the 1 ms run granularity aside)
  CHECK(fired_us - t_last > c.reference_timeout_us);
  CHECK(fired_us - t_last <= c.reference_timeout_us + c.period_us + 1000);
  CHECK(r.serial.sent.substr(before.size()) == "watchdog reference\n");
  CHECK(r.app.telemetry().reference_timeouts == 1);
  // the hold: the reference is the link's angle when it fired, at rest, and the link stays there
  CHECK(r.app.telemetry().theta_ref_rad == theta_at_fire);
  CHECK(r.app.telemetry().omega_ref_rad_s == 0.0);
  r.run_ms(1000);
  CHECK(r.model.theta_j == doctest::Approx(theta_at_fire).epsilon(0.01));
  CHECK(r.app.state() == rigfw::BoardState::running);
  CHECK(r.app.telemetry().reference_timeouts == 1); // once per silence
  // references again: tracked, the hold over
  for (int k = 0; k < 40; ++k) {
    r.app.set_reference(0.1, 0.0);
    r.run_ms(40);
    CHECK_FALSE(r.app.telemetry().reference_timed_out);
  }
  CHECK(r.model.theta_j == doctest::Approx(0.1).epsilon(0.02));
  CHECK(r.app.telemetry().reference_timeouts == 1);
}

TEST_CASE("without a timeout the watchdog is off: the last reference stands") {
  Rig r(config());
  r.start();
  r.app.set_reference(0.25, 0.0);
  r.run_ms(2000);
  CHECK_FALSE(r.app.telemetry().reference_timed_out);
  CHECK(r.app.telemetry().theta_ref_rad == 0.25);
}

TEST_CASE("both encoders' zero next to their wrap: steps either way read through 16383 -> 0") {
  joint::Config<double> c = config();
  c.link_encoder.zero_counts = 16380;
  c.motor_encoder.zero_counts = 5;
  Rig r(c);
  r.link.zero = 16380;
  r.motor_side.zero = 5;
  r.start();
  for (double target : {-0.3, 0.3, 0.0}) {
    r.app.set_reference(target, 0.0);
    r.run_ms(1500);
    CHECK(std::fabs(r.model.theta_j - target) < 0.003); // 1 % of the step
  }
  // a misread wrap would have been a turn of spring extension
  CHECK(r.app.fault() == joint::Fault::none);
  CHECK(r.max_abs_extension < 0.35);
}

TEST_CASE("an over-extended spring stops the motor and latches its fault until a reset") {
  Rig r(config());
  r.start();
  r.model.link_locked = true; // the link is held: the motor winds the spring
  r.app.set_reference(0.5, 0.0);
  r.run_ms(1000);
  CHECK(r.app.fault() == joint::Fault::spring_overextended);
  CHECK(r.app.state() == rigfw::BoardState::emergency);
  CHECK_FALSE(r.motor.enable);
  CHECK(r.app.telemetry().u_V == 0.0);
  CHECK(r.serial.sent == "state ready\nstate running\nfault spring_overextended\nstate emergency\n");
  // the motor coasts back and the spring relaxes: the fault stays
  r.model.link_locked = false;
  r.run_ms(1000);
  CHECK(std::fabs(r.app.telemetry().spring_extension_rad) < 0.05);
  CHECK(r.app.fault() == joint::Fault::spring_overextended);
  r.serial.send_line("start");
  r.run_ms(100);
  CHECK(r.app.state() == rigfw::BoardState::emergency);
  CHECK_FALSE(r.motor.enable);
  r.serial.send_line("reset");
  r.run_ms(10);
  CHECK(r.app.state() == rigfw::BoardState::idle);
  CHECK(r.app.fault() == joint::Fault::none);
  r.start();
  CHECK(r.motor.enable);
}

TEST_CASE("either end switch stops the motor with its own code; a lasting one defeats a reset") {
  for (bool low : {true, false}) {
    CAPTURE(low);
    Rig r(config());
    r.start();
    r.app.set_reference(0.1, 0.0);
    r.run_ms(100);
    REQUIRE(r.motor.enable);
    (low ? r.switches.closed.low : r.switches.closed.high) = true;
    r.run_ms(5);
    CHECK(r.app.fault() == (low ? joint::Fault::end_switch_low : joint::Fault::end_switch_high));
    CHECK(r.app.state() == rigfw::BoardState::emergency);
    CHECK_FALSE(r.motor.enable);
    // still closed: after the reset the fault is found again at once
    r.serial.send_line("reset");
    r.run_ms(10);
    CHECK(r.app.state() == rigfw::BoardState::emergency);
    CHECK_FALSE(r.motor.enable);
    r.switches.closed = {};
    r.serial.send_line("reset");
    r.run_ms(10);
    CHECK(r.app.state() == rigfw::BoardState::idle);
    CHECK(r.app.fault() == joint::Fault::none);
  }
}

TEST_CASE("an encoder that stops answering is a fault of its own") {
  Rig r(config());
  r.start();
  r.motor_side.answers = false;
  r.run_ms(10);
  CHECK(r.app.fault() == joint::Fault::motor_encoder);
  CHECK_FALSE(r.motor.enable);
  r.motor_side.answers = true;
  r.link.answers = false;
  r.serial.send_line("reset");
  r.run_ms(10);
  CHECK(r.app.fault() == joint::Fault::link_encoder);
}

TEST_CASE("the period runs on the microsecond clock through its wrap, late calls skip periods") {
  Rig r(config());
  r.clock.us = 0xFFFFFFFFu - 12000u; // 12 ms before the wrap
  r.run_ms(100);
  CHECK(r.control_periods == 20);
  CHECK(r.app.telemetry().missed_periods == 0);
  // a main loop stalled for 12 ms: two periods are missed, the phase is kept
  r.clock.us += 12000;
  CHECK(r.app.tick(r.io));
  CHECK(r.app.telemetry().missed_periods == 2);
  r.run_ms(100);
  CHECK(r.app.telemetry().periods == 20 + 1 + 20);
}

TEST_CASE("what the serial line does not take is counted, not retried") {
  Rig r(config());
  r.serial.room = 4;
  r.start();
  CHECK(r.serial.sent == "stat read\nstat runn\n");
  // "state" " " "ready" "\n", "state" " " "running" "\n": 1 + 1 + 1 + 3 bytes not taken
  CHECK(r.app.telemetry().serial_dropped == 6);
}
