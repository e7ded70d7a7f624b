// One leg's bus in emulated time (mainboard/leg_bus_master.hpp over righost/half_duplex_bus.hpp):
// the main board polls the leg's hip/wheel board and two joint boards, each its own app, link
// handler and flash, at the schedule's 1 Mbit/s and 10 ms cycle. Shown: every board greeted and
// running on the references sent, its state back every cycle, no collision, no timeout, and the
// bus's utilization equal to the schedule's bytes; the emergency stop reaches every board and its
// motors are at 0 V within one slot and the stop frame, less than a joint's control period; a
// board that restarts is greeted again and polled; a dead board costs its slot's deadline each
// cycle and nothing else; a master that falls silent leaves every board holding within its
// watchdog's timeout plus one control period. CI.
#include <doctest/doctest.h>

#include <cstdint>
#include <memory>
#include <optional>

#include "firmware/leg_boards.hpp"
#include "mainboard/leg_bus_master.hpp"
#include "righost/half_duplex_bus.hpp"

using leg_bus_test::HipBoard;
using leg_bus_test::JointBoard;

namespace {

constexpr std::uint8_t leg = 2;

// the leg: its bus, the master on it, the three boards; stepped every 10 us of emulated time
struct Leg {
  mainboard::LegBusConfig config;
  righost::HalfDuplexBus bus{config.baud};
  righost::HalfDuplexBus::Port& master_line = bus.attach();
  mainboard::LegBusMaster<float> master{leg, config, 0x0301};
  HipBoard hip{bus.attach(), leg};
  JointBoard joint1{bus.attach(), leg, 1};
  JointBoard joint2{bus.attach(), leg, 2};
  std::uint32_t now_us = 0;
  bool master_alive = true;
  bool joint2_alive = true;

  Leg() {
    rigfw::LegReference<float> r;
    r.hip = {{leg, 0}, rigfw::LegMode::run, 0.2f, 3.0f};
    r.joint[0] = {{leg, 1}, rigfw::LegMode::run, 0.1f, 0.0f};
    r.joint[1] = {{leg, 2}, rigfw::LegMode::run, -0.2f, 0.0f};
    master.set_references(r);
  }
  void step() {
    now_us += 10;
    bus.advance(now_us);
    if (master_alive) master.poll(now_us, master_line);
    hip.run(now_us);
    joint1.run(now_us);
    if (joint2_alive) joint2.run(now_us);
  }
  void run_for(std::uint32_t us) {
    for (std::uint32_t end = now_us + us; now_us < end;) step();
  }
};

} // namespace

TEST_CASE("leg bus: the schedule greets and polls every board each cycle, at the utilization its bytes give") {
  Leg l;
  l.run_for(50'000);
  for (std::uint8_t b = 0; b < 3; ++b) CHECK(l.master.greeted(b));
  // from here on: a whole number of cycles, every board answering every time
  const mainboard::LegBusCounts before = l.master.counts();
  const std::uint64_t busy_before = l.bus.busy_ns();
  constexpr std::uint32_t cycles = 100;
  l.run_for(cycles * l.config.cycle_us);
  const mainboard::LegBusCounts& c = l.master.counts();
  CHECK(c.cycles - before.cycles == cycles);
  CHECK(c.polls - before.polls == 3 * cycles);
  CHECK(c.states - before.states == 3 * cycles);
  CHECK(c.timeouts == 0);
  CHECK(c.overruns == 0);
  CHECK(c.bad_frames == 0);
  CHECK(l.bus.collisions() == 0);

  // every board runs on what was sent
  CHECK(l.hip.app->state() == rigfw::BoardState::running);
  CHECK(l.hip.app->telemetry().hip_ref_rad == 0.2f);
  CHECK(l.hip.app->telemetry().wheel_ref_rad_s == 3.0f);
  CHECK(l.joint1.app->state() == rigfw::BoardState::running);
  CHECK(l.joint1.app->telemetry().theta_ref_rad == 0.1f);
  CHECK(l.joint2.app->telemetry().theta_ref_rad == -0.2f);
  // and the master holds their states, each from this cycle
  const rigfw::LegState<float>& s = l.master.states();
  CHECK(s.hip.from.leg == leg);
  CHECK(s.hip.state == rigfw::BoardState::running);
  CHECK(s.joint[0].from.joint == 1);
  CHECK(s.joint[1].from.joint == 2);
  for (std::uint8_t b = 0; b < 3; ++b) CHECK(l.now_us - l.master.state_time_us(b) < l.config.cycle_us);

  // utilization: each cycle three references out, two joint states and a hip state back
  const double cycle_bytes = 3.0 * mainboard::frame_wire_bytes(rigfw::reference_message_bytes) +
                             2.0 * mainboard::frame_wire_bytes(rigfw::joint_state_message_bytes) +
                             mainboard::frame_wire_bytes(rigfw::hip_state_message_bytes);
  const double expected = cycle_bytes * 10.0 / l.config.baud / (l.config.cycle_us * 1e-6);
  const double measured = static_cast<double>(l.bus.busy_ns() - busy_before) * 1e-9 / (cycles * l.config.cycle_us * 1e-6);
  CHECK(measured == doctest::Approx(expected).epsilon(0.01));
  CHECK(measured < 0.5); // room for a routed exchange of the largest frames each cycle
  MESSAGE("leg bus at " << l.config.baud << " bit/s, cycle " << l.config.cycle_us << " us: " << cycle_bytes
                        << " bytes a cycle, utilization " << measured * 100 << " % (schedule " << expected * 100 << " %)");
}

TEST_CASE("leg bus: the emergency stop reaches every board; their motors are at 0 V within a slot and the stop frame") {
  Leg l;
  // the worst case: a slot has just begun (the hip's, with the longest answer)
  const auto slot_us = [&](std::size_t answer) {
    return (mainboard::frame_wire_bytes(rigfw::reference_message_bytes) + mainboard::frame_wire_bytes(answer)) * 10u + l.config.turnaround_us;
  };
  const std::uint32_t bound = static_cast<std::uint32_t>(slot_us(rigfw::hip_state_message_bytes) + mainboard::frame_wire_bytes(0) * 10u) + 20;
  int trials = 0;
  std::uint32_t worst = 0;
  // the command at 59 points of a cycle, in steps of 170 us
  for (std::uint32_t offset = 0; offset < l.config.cycle_us; offset += 170) {
    Leg t;
    t.run_for(40'000 + offset);
    REQUIRE(t.joint2.motor_on());
    const std::uint32_t at = t.now_us;
    t.master.emergency_stop();
    while ((t.joint1.motor_on() || t.joint2.motor_on() || t.hip.motor_on()) && t.now_us - at < 20'000) t.step();
    const std::uint32_t took = t.now_us - at;
    CHECK(took <= bound);
    worst = std::max(worst, took);
    t.run_for(20'000);
    CHECK(t.joint1.app->state() == rigfw::BoardState::emergency);
    CHECK(t.joint2.app->state() == rigfw::BoardState::emergency);
    CHECK(t.hip.app->state() == rigfw::BoardState::emergency);
    CHECK_FALSE(t.joint1.motor_on());
    CHECK_FALSE(t.hip.motor_on());
    CHECK(t.master.counts().estops == 1);
    ++trials;
  }
  CHECK(bound < joint::Config<float>{}.period_us); // within a joint's control period
  MESSAGE("emergency stop: all motors at 0 V within " << worst << " us of the command (bound " << bound << " us), " << trials
                                                     << " points of the cycle");
}

TEST_CASE("leg bus: a restarted board is greeted again; a dead one costs its deadline and nothing else") {
  Leg l;
  l.run_for(100'000);
  l.joint2.boot(0x999);
  l.run_for(100'000);
  CHECK(l.master.counts().restarts >= 1);
  CHECK(l.master.greeted(2));
  CHECK(l.joint2.app->state() == rigfw::BoardState::running);
  CHECK(l.now_us - l.master.state_time_us(2) < l.config.cycle_us);

  l.joint2_alive = false;
  const mainboard::LegBusCounts before = l.master.counts();
  l.run_for(50 * l.config.cycle_us);
  const mainboard::LegBusCounts& c = l.master.counts();
  CHECK(c.timeouts - before.timeouts >= 49);
  CHECK(c.overruns == 0);
  CHECK(c.states - before.states >= 2 * 49); // the others, every cycle
  CHECK(l.now_us - l.master.state_time_us(0) < l.config.cycle_us);
  CHECK(l.now_us - l.master.state_time_us(1) < l.config.cycle_us);
}

TEST_CASE("leg bus: a master that falls silent leaves every board holding within its timeout plus one period") {
  Leg l;
  l.run_for(200'000);
  // the last reference each board took is its state's time at the master
  l.master_alive = false;
  const std::uint32_t last_hip = l.master.state_time_us(0), last_joint = l.master.state_time_us(1);
  std::uint32_t hip_held = 0, joint_held = 0;
  while ((hip_held == 0 || joint_held == 0) && l.now_us < 1'000'000) {
    l.step();
    if (hip_held == 0 && l.hip.app->telemetry().reference_timed_out) hip_held = l.now_us;
    if (joint_held == 0 && l.joint1.app->telemetry().reference_timed_out) joint_held = l.now_us;
  }
  REQUIRE(hip_held != 0);
  REQUIRE(joint_held != 0);
  // each board took its last reference before the master had its answer
  CHECK(hip_held - last_hip > 100'000 - 1'000);
  CHECK(hip_held - last_hip <= 100'000 + hip::Config<float>{}.period_us);
  CHECK(joint_held - last_joint > 100'000 - 1'000);
  CHECK(joint_held - last_joint <= 100'000 + joint::Config<float>{}.period_us);
  CHECK(l.joint2.app->telemetry().reference_timed_out);
}
