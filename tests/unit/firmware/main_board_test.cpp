// The whole robot's boards in emulated time (mainboard/main_board.hpp): the host on the main
// board's USB link, the main board and its four leg buses at 1 Mbit/s, the twelve leg boards. No
// physics: the boards' sensors stay where they are, which is all these properties need. Shown: a
// twist from the host reaches every wheel's board as its reference; keep-alives keep it going and
// a silent host stops the robot within the main board's watchdog timeout; the host's emergency
// stop, broadcast, puts all twelve boards' motors at 0 V within a leg slot and the stop frame; the
// host greets a leg board through the main board's routing and reads and writes its parameters,
// while the main board's own schedule goes on. CI.
#include <doctest/doctest.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "firmware/board_requests.hpp"
#include "firmware/robot_boards.hpp"

using leg_bus_test::Host;
using leg_bus_test::Robot;
using rigfw::LinkResult;
using rigfw::MessageId;

namespace {

std::vector<std::uint8_t> twist_bytes(float v, float vn, float omega) {
  std::vector<std::uint8_t> p(12);
  rigfw::detail::put_u32(p.data(), rigfw::float_bits(v));
  rigfw::detail::put_u32(p.data() + 4, rigfw::float_bits(vn));
  rigfw::detail::put_u32(p.data() + 8, rigfw::float_bits(omega));
  return p;
}

} // namespace

TEST_CASE("main board: a twist from the host reaches every wheel; a silent host stops the robot within the watchdog's timeout") {
  Robot r;
  Host h(r);
  const std::size_t main = h.add(rigfw::main_board_address);
  REQUIRE(h.greet(main) == LinkResult::greeted);
  REQUIRE(h.ask(main, MessageId::body_twist, twist_bytes(0.3f, 0.0f, 0.0f)).first == LinkResult::done);
  // keep-alives every 100 ms for a second: the robot goes on
  for (int k = 0; k < 10; ++k) {
    r.run_for(100'000);
    h.send_without_answer(main, MessageId::keep_alive);
  }
  r.run_for(10'000);
  CHECK(r.main->counts().watchdog_stops == 0);
  for (const auto& l : r.leg) {
    CHECK(l->hip.app->state() == rigfw::BoardState::running);
    CHECK(l->hip.app->telemetry().wheel_ref_rad_s > 1.0f); // 0.3 m/s at the rim
  }
  // silence: the main board stops the robot within its timeout, the wheels' references go to 0
  const std::uint32_t last = r.now_us - 10'000;
  std::uint32_t stopped = 0;
  while (r.now_us - last < 1'000'000 && stopped == 0) {
    r.step();
    if (r.main->app().telemetry().twist_ref.v == 0.0f && r.main->counts().watchdog_stops == 1) stopped = r.now_us;
  }
  REQUIRE(stopped != 0);
  CHECK(stopped - last > r.config.host_timeout_us);
  const std::uint32_t main_period = 40'000;
  CHECK(stopped - last <= r.config.host_timeout_us + main_period); // the stop is commanded at the app's next tick
  r.run_for(main_period + 2 * r.config.bus.cycle_us);
  for (const auto& l : r.leg) CHECK(l->hip.app->telemetry().wheel_ref_rad_s == 0.0f);
  MESSAGE("host silent: robot stopped " << (stopped - last) / 1000.0 << " ms after its last frame (timeout "
                                        << r.config.host_timeout_us / 1000 << " ms)");
}

TEST_CASE("main board: the host's emergency stop, broadcast, puts all twelve boards' motors at 0 V at once") {
  Robot r;
  Host h(r);
  const std::size_t main = h.add(rigfw::main_board_address);
  REQUIRE(h.greet(main) == LinkResult::greeted);
  REQUIRE(h.ask(main, MessageId::body_twist, twist_bytes(0.3f, 0.0f, 0.2f)).first == LinkResult::done);
  r.run_for(100'000);
  REQUIRE(r.any_motor_on());
  h.broadcast_stop(main);
  const std::uint32_t at = r.now_us;
  while (r.any_motor_on() && r.now_us - at < 20'000) r.step();
  const std::uint32_t took = r.now_us - at;
  const std::uint32_t bound = static_cast<std::uint32_t>((mainboard::frame_wire_bytes(rigfw::reference_message_bytes) +
                                                          mainboard::frame_wire_bytes(rigfw::hip_state_message_bytes) +
                                                          mainboard::frame_wire_bytes(0)) *
                                                         10u) +
                              r.config.bus.turnaround_us + 20;
  CHECK(took <= bound);
  r.run_for(50'000);
  for (const auto& l : r.leg) {
    CHECK(l->hip.app->state() == rigfw::BoardState::emergency);
    CHECK(l->joint1.app->state() == rigfw::BoardState::emergency);
    CHECK(l->joint2.app->state() == rigfw::BoardState::emergency);
  }
  CHECK_FALSE(r.any_motor_on());
  CHECK(r.main->app().telemetry().twist_ref.v == 0.0f);
  CHECK(r.host_line.sent.empty()); // a broadcast has no answer
  MESSAGE("host's emergency stop: all 12 boards' motors at 0 V " << took << " us after it reached the main board (bound " << bound << " us)");
}

TEST_CASE("main board: the host reads and writes a leg board's parameters through the routing, the schedule going on") {
  Robot r;
  Host h(r);
  const std::size_t main = h.add(rigfw::main_board_address);
  const std::size_t joint = h.add(rigfw::leg_board_address(2, 1));
  const std::size_t nowhere = h.add(rigfw::bus_address(9, 0));
  REQUIRE(h.greet(main) == LinkResult::greeted);
  r.run_for(50'000);
  const mainboard::LegBusCounts before = r.main->bus(2).counts();
  REQUIRE(h.greet(joint) == LinkResult::greeted);
  const auto got = h.ask(joint, MessageId::param_get, leg_bus_test::index_bytes(joint::Param::k_theta_j));
  REQUIRE(got.first == LinkResult::done);
  CHECK(leg_bus_test::value_of(h.payload) == -153.2865f);
  CHECK(got.second < 2 * r.config.bus.cycle_us);
  // the joint runs (the main board's references): its gains are not to change now
  REQUIRE(r.leg[2]->joint1.app->state() == rigfw::BoardState::running);
  const auto set = h.ask(joint, MessageId::param_set, leg_bus_test::set_bytes(joint::Param::k_theta_j, -150.0f));
  CHECK(set.first == LinkResult::refused);
  REQUIRE(h.ask(joint, MessageId::identity_get).first == LinkResult::done);
  CHECK(h.payload[0] == 2);
  CHECK(h.payload[1] == 1);
  // the main board's schedule was not disturbed
  const mainboard::LegBusCounts& c = r.main->bus(2).counts();
  CHECK(c.timeouts == before.timeouts);
  CHECK(c.routed - before.routed == 4);
  CHECK(c.routed_answers - before.routed_answers == 4);
  CHECK(c.overruns == 0);
  // an address on no bus: counted, never answered
  CHECK(h.greet(nowhere) == LinkResult::none);
  CHECK(r.main->counts().not_routable == 1);
  CHECK(r.main->counts().route_refused == 0);
}

TEST_CASE("main board: while boards run, a stop behind the longest routed exchange allowed still lands within a joint's period") {
  Robot r;
  Host h(r);
  const std::size_t main = h.add(rigfw::main_board_address);
  const std::size_t joint = h.add(rigfw::leg_board_address(3, 2));
  REQUIRE(h.greet(main) == LinkResult::greeted);
  REQUIRE(h.ask(main, MessageId::body_twist, twist_bytes(0.3f, 0.0f, 0.0f)).first == LinkResult::done);
  REQUIRE(h.greet(joint) == LinkResult::greeted);
  r.run_for(30'000);
  REQUIRE(r.any_motor_on());
  // a 240-byte ping would hold the bus 5.2 ms: refused while the boards run, never answered
  const std::vector<std::uint8_t> big(rigfw::max_payload_bytes, 0x55);
  CHECK(h.ask(joint, MessageId::ping, big).first == LinkResult::none);
  h.ends[joint].give_up();
  CHECK(r.main->bus(3).counts().route_too_long >= 1);
  // the longest ping allowed: its slot (frame, echo, turnaround) within running_slot_max_us
  std::size_t len = rigfw::max_payload_bytes;
  while ((2 * mainboard::frame_wire_bytes(len) * 10 + r.config.bus.turnaround_us) > r.config.bus.running_slot_max_us) --len;
  const std::vector<std::uint8_t> allowed(len, 0x55);
  std::uint8_t wire[rigfw::max_wire_bytes];
  h.write(wire, h.ends[joint].request(MessageId::ping, allowed.data(), static_cast<std::uint8_t>(allowed.size()), true, wire));
  // the stop as soon as that ping's slot has begun on its bus
  const std::uint32_t routed_before = r.main->bus(3).counts().routed;
  while (r.main->bus(3).counts().routed == routed_before) r.step();
  h.broadcast_stop(main);
  const std::uint32_t at = r.now_us;
  while (r.any_motor_on() && r.now_us - at < 20'000) r.step();
  const std::uint32_t took = r.now_us - at;
  const std::uint32_t bound = r.config.bus.running_slot_max_us + static_cast<std::uint32_t>(mainboard::frame_wire_bytes(0) * 10) + 20;
  CHECK(took <= bound);
  CHECK(took > r.config.bus.running_slot_max_us / 2); // it did wait for the exchange
  CHECK(bound < joint::Config<float>{}.period_us);
  CHECK_FALSE(r.any_motor_on());
  CHECK(r.leg[3]->bus.collisions() == 0);
  // stopped, the boards take the long ping
  r.run_for(20'000);
  CHECK(h.ask(joint, MessageId::ping, big).first == LinkResult::done);
  CHECK(h.payload == big);
  MESSAGE("a stop behind a " << len << "-byte routed ping (the longest allowed while boards run): all motors at 0 V " << took
                             << " us after it reached the main board (bound " << bound << " us)");
}
