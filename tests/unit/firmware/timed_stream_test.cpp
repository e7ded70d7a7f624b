// The main board's timed streams (mainboard/timed_stream.hpp) on their own, and through the host
// link of the whole main board (mainboard/main_board.hpp): rows driven at the app's ticks on the
// board's clock, linear between rows, the robot stopped after the last; a full queue, a row out of
// order, a late row, a repeated request; a stream of the legs' references driven as given. CI.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "firmware/robot_boards.hpp"
#include "mainboard/timed_stream.hpp"

using mainboard::StreamKind;
using mainboard::TimedStream;
using Take = TimedStream<float>::Take;

namespace {
// a twist row's push
Take push(TimedStream<float>& s, std::uint32_t now, std::uint32_t next_tick, std::uint32_t t, float v, float vn, float omega, std::uint8_t flags) {
  const float values[3] = {v, vn, omega};
  return s.push(now, next_tick, t, StreamKind::twist, values, flags);
}
} // namespace

TEST_CASE("twist stream: its clock starts at the next tick; linear between rows; stops after the last") {
  TimedStream<float> s;
  CHECK_FALSE(s.active());
  // the first row at board time 1000 us, the app's next tick at 40000 us: stream time 0 there
  REQUIRE(push(s, 1000, 40000, 0, 0, 0, 0, mainboard::stream_first) == Take::taken);
  REQUIRE(push(s, 1100, 40000, 100000, 0.4f, 0, 0.2f, 0) == Take::taken);
  CHECK(s.stream_time_us(1000) == -39000);
  CHECK(s.active());
  TimedStream<float>::Values w;
  REQUIRE(s.at_tick(40000, w));
  CHECK(w[0] == 0.0f);
  REQUIRE(s.at_tick(80000, w)); // 40 % of the way to the second row
  CHECK(w[0] == doctest::Approx(0.16f));
  CHECK(w[2] == doctest::Approx(0.08f));
  // the host has not sent the next row: the stream is starved at the tick past its last row
  CHECK_FALSE(s.starved(120000));
  CHECK(s.starved(160000));
  REQUIRE(push(s, 1200, 40000, 200000, 0.2f, 0.1f, 0, mainboard::stream_last) == Take::taken);
  CHECK_FALSE(s.starved(160000)); // the last row ends it: never starved after
  REQUIRE(s.at_tick(160000, w));  // stream time 120 ms: 20 % from the second row to the third
  CHECK(w[0] == doctest::Approx(0.36f));
  CHECK(w[1] == doctest::Approx(0.02f));
  REQUIRE(s.at_tick(240000, w)); // exactly at the last row: its twist
  CHECK(w[0] == doctest::Approx(0.2f));
  CHECK_FALSE(s.at_tick(280000, w)); // after it: stop
  CHECK_FALSE(s.active());
  CHECK(s.late() == 0);
}

TEST_CASE("twist stream: a full queue, a row out of order, a row without a stream and a late row") {
  TimedStream<float> s;
  CHECK(push(s, 0, 0, 5, 0, 0, 0, 0) == Take::not_started);
  CHECK(push(s, 0, 0, 0x80000000u, 0, 0, 0, mainboard::stream_first) == Take::too_late); // past the int32 clock
  REQUIRE(push(s, 0, 0, 0, 0, 0, 0, mainboard::stream_first) == Take::taken);
  CHECK(push(s, 0, 0, 0, 0, 0, 0, 0) == Take::out_of_order); // not after the last
  for (std::uint32_t k = 1; k < TimedStream<float>::capacity; ++k) REQUIRE(push(s, 0, 0, k * 1000, 0, 0, 0, 0) == Take::taken);
  CHECK(s.free() == 0);
  CHECK(push(s, 0, 0, 99000, 0, 0, 0, 0) == Take::full);
  // ticks spend rows and make room
  TimedStream<float>::Values w;
  REQUIRE(s.at_tick(10500, w));
  CHECK(s.free() == 10);
  // a row whose time has passed on the board's clock is taken, and counted late
  REQUIRE(push(s, 50000, 0, 40000, 0, 0, 0, 0) == Take::taken);
  CHECK(s.late() == 1);
  // a new stream starts over
  REQUIRE(push(s, 60000, 80000, 0, 1, 0, 0, mainboard::stream_first | mainboard::stream_last) == Take::taken);
  CHECK(s.free() == TimedStream<float>::capacity - 1);
  CHECK(s.late() == 0);
}

namespace {
std::vector<std::uint8_t> row(std::uint32_t t_us, float v, float omega, std::uint8_t flags) {
  std::vector<std::uint8_t> p(17);
  rigfw::detail::put_u32(p.data(), t_us);
  rigfw::detail::put_u32(p.data() + 4, rigfw::float_bits(v));
  rigfw::detail::put_u32(p.data() + 8, rigfw::float_bits(0));
  rigfw::detail::put_u32(p.data() + 12, rigfw::float_bits(omega));
  p[16] = flags;
  return p;
}
using rigfw::LinkResult;
using rigfw::MessageId;

// the whole robot's boards, and the host greeted by the main board
struct Greeted {
  leg_bus_test::Robot r;
  leg_bus_test::Host h{r};
  std::size_t main = h.add(rigfw::main_board_address);
  Greeted() { REQUIRE(h.greet(main) == LinkResult::greeted); }
};
} // namespace

TEST_CASE("twist stream through the main board: rows answered with its state, driven on its clock, a lost answer not taken twice") {
  Greeted g;
  auto& [r, h, main] = g;
  r.run_for(100'000);
  REQUIRE(h.ask(main, MessageId::twist_stream, row(0, 0.2f, 0, mainboard::stream_first)).first == LinkResult::done);
  REQUIRE(h.payload.size() == 7);
  const auto stream_time = static_cast<std::int32_t>(rigfw::detail::get_u32(h.payload.data()));
  CHECK(stream_time < 0); // before the app's next tick
  CHECK(stream_time >= -40'000);
  CHECK(h.payload[4] == TimedStream<float>::capacity - 1);
  // the answer to the second row lost: the host sends it again, the board takes it once
  h.lose_next_answer = true;
  const auto second = row(200'000, 0.2f, 0.5f, 0);
  std::uint8_t wire[rigfw::max_wire_bytes];
  const std::size_t n = h.ends[main].request(MessageId::twist_stream, second.data(), 17, true, wire);
  CHECK(h.exchange(main, wire, n, 20'000).first == LinkResult::none);
  const std::size_t again = h.ends[main].retry(wire);
  REQUIRE(h.exchange(main, wire, again).first == LinkResult::done);
  CHECK(h.payload[4] == TimedStream<float>::capacity - 2);
  REQUIRE(h.ask(main, MessageId::twist_stream, row(400'000, 0.0f, 0.0f, mainboard::stream_last)).first == LinkResult::done);
  // just after the app's tick at stream time 120 ms (its ticks every 40 ms from the origin): 60 %
  // of the way from the first row to the second
  const std::int32_t now_stream = static_cast<std::int32_t>(rigfw::detail::get_u32(h.payload.data()));
  r.run_for(static_cast<std::uint32_t>(120'000 - now_stream) + 1000);
  CHECK(r.main->app().telemetry().twist_ref.v == doctest::Approx(0.2f));
  CHECK(r.main->app().telemetry().twist_ref.omega == doctest::Approx(0.3f));
  // after the last row the robot is stopped, and the stream is over
  r.run_for(400'000);
  CHECK(r.main->app().telemetry().drive == mainboard::Drive::stop);
  CHECK_FALSE(r.main->stream().active());
  // a twist that is not a number is refused
  REQUIRE(h.ask(main, MessageId::twist_stream, row(0, std::numeric_limits<float>::quiet_NaN(), 0, mainboard::stream_first)).first == LinkResult::refused);
  CHECK(h.last_fault == rigfw::Fault::bad_payload);
}

TEST_CASE("joint stream through the main board: each leg's steer, wheel and posture driven as given; twist rows then refused") {
  Greeted g;
  auto& [r, h, main] = g;
  r.run_for(100'000);
  // every leg steered to 0.5 rad with its wheel at 0.2 m/s, its joints at 0.1 and -0.2 rad, from t = 0 on
  const auto joint_row = [](std::uint32_t t_us, std::uint8_t flags) {
    std::vector<std::uint8_t> p(69);
    rigfw::detail::put_u32(p.data(), t_us);
    for (int l = 0; l < 4; ++l) {
      const float v[4] = {0.5f, 0.2f, 0.1f, -0.2f};
      for (int k = 0; k < 4; ++k) rigfw::detail::put_u32(p.data() + 4 + 16 * l + 4 * k, rigfw::float_bits(v[k]));
    }
    p[68] = flags;
    return p;
  };
  REQUIRE(h.ask(main, MessageId::joint_stream, joint_row(0, mainboard::stream_first)).first == LinkResult::done);
  // a twist row in a joint stream is out of order (the stream still open)
  REQUIRE(h.ask(main, MessageId::twist_stream, row(500'000, 0.1f, 0, 0)).first == LinkResult::refused);
  CHECK(h.last_fault == rigfw::Fault::bad_payload);
  REQUIRE(h.ask(main, MessageId::joint_stream, joint_row(1'000'000, mainboard::stream_last)).first == LinkResult::done);
  // after the last row, nothing more: no stream is open
  REQUIRE(h.ask(main, MessageId::joint_stream, joint_row(2'000'000, 0)).first == LinkResult::refused);
  CHECK(h.last_fault == rigfw::Fault::no_stream);
  r.run_for(300'000);
  CHECK(r.main->app().telemetry().drive == mainboard::Drive::joints);
  for (const auto& l : r.leg) {
    CHECK(l->hip.app->telemetry().wheel_ref_rad_s == doctest::Approx(0.2f / 0.05f)); // the rim speed over the wheel's radius
    CHECK(l->joint1.app->telemetry().theta_ref_rad == doctest::Approx(0.1f));
    CHECK(l->joint2.app->telemetry().theta_ref_rad == doctest::Approx(-0.2f));
  }
  // the twist the wheels stand for: all four parallel at 0.2 m/s, 0.5 rad off the body's x axis
  CHECK(r.main->app().telemetry().twist_ref.v == doctest::Approx(0.2f * std::cos(0.5f)).epsilon(0.01));
  CHECK(r.main->app().telemetry().twist_ref.vn == doctest::Approx(0.2f * std::sin(0.5f)).epsilon(0.01));
  // after the last row: stopped
  r.run_for(800'000);
  CHECK(r.main->app().telemetry().drive == mainboard::Drive::stop);
}

TEST_CASE("joint position: a spring joint's posture reference held by the main board; a hip or a bad angle refused") {
  Greeted g;
  auto& [r, h, main] = g;
  const auto position = [](std::uint8_t leg, std::uint8_t joint, float theta) {
    std::vector<std::uint8_t> p(6);
    p[0] = leg, p[1] = joint;
    rigfw::detail::put_u32(p.data() + 2, rigfw::float_bits(theta));
    return p;
  };
  REQUIRE(h.ask(main, MessageId::joint_position, position(2, 1, 0.3f)).first == LinkResult::done);
  r.run_for(200'000);
  CHECK(r.leg[2]->joint1.app->telemetry().theta_ref_rad == doctest::Approx(0.3f));
  CHECK(r.leg[1]->joint1.app->telemetry().theta_ref_rad != doctest::Approx(0.3f));
  for (const auto& bad : {position(2, 0, 0.1f), position(4, 1, 0.1f), position(0, 1, std::numeric_limits<float>::infinity())}) {
    REQUIRE(h.ask(main, MessageId::joint_position, bad).first == LinkResult::refused);
    CHECK(h.last_fault == rigfw::Fault::bad_payload);
  }
}
