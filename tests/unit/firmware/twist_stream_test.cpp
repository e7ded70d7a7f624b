// The main board's timed twists (mainboard/twist_stream.hpp) on their own, and through the host
// link of the whole main board (mainboard/main_board.hpp): rows driven at the app's ticks on the
// board's clock, linear between rows, the robot stopped after the last; a full queue, a row out of
// order, a late row, a repeated request. CI.
#include <doctest/doctest.h>

#include <cstdint>
#include <limits>
#include <vector>

#include "firmware/robot_boards.hpp"
#include "mainboard/twist_stream.hpp"

using mainboard::TwistStream;
using Take = TwistStream<float>::Take;
using rigfw::BodyTwist;

TEST_CASE("twist stream: its clock starts at the next tick; linear between rows; stops after the last") {
  TwistStream<float> s;
  CHECK_FALSE(s.active());
  // the first row at board time 1000 us, the app's next tick at 40000 us: stream time 0 there
  REQUIRE(s.push(1000, 40000, 0, {0, 0, 0}, mainboard::twist_stream_first) == Take::taken);
  REQUIRE(s.push(1100, 40000, 100000, {0.4f, 0, 0.2f}, 0) == Take::taken);
  CHECK(s.stream_time_us(1000) == -39000);
  CHECK(s.active());
  BodyTwist<float> w;
  REQUIRE(s.at_tick(40000, w));
  CHECK(w.v == 0.0f);
  REQUIRE(s.at_tick(80000, w)); // 40 % of the way to the second row
  CHECK(w.v == doctest::Approx(0.16f));
  CHECK(w.omega == doctest::Approx(0.08f));
  // the host has not sent the next row: the stream is starved at the tick past its last row
  CHECK_FALSE(s.starved(120000));
  CHECK(s.starved(160000));
  REQUIRE(s.push(1200, 40000, 200000, {0.2f, 0.1f, 0}, mainboard::twist_stream_last) == Take::taken);
  CHECK_FALSE(s.starved(160000)); // the last row ends it: never starved after
  REQUIRE(s.at_tick(160000, w));  // stream time 120 ms: 20 % from the second row to the third
  CHECK(w.v == doctest::Approx(0.36f));
  CHECK(w.vn == doctest::Approx(0.02f));
  REQUIRE(s.at_tick(240000, w)); // exactly at the last row: its twist
  CHECK(w.v == doctest::Approx(0.2f));
  CHECK_FALSE(s.at_tick(280000, w)); // after it: stop
  CHECK_FALSE(s.active());
  CHECK(s.late() == 0);
}

TEST_CASE("twist stream: a full queue, a row out of order, a row without a stream and a late row") {
  TwistStream<float> s;
  CHECK(s.push(0, 0, 5, {}, 0) == Take::not_started);
  REQUIRE(s.push(0, 0, 0, {}, mainboard::twist_stream_first) == Take::taken);
  CHECK(s.push(0, 0, 0, {}, 0) == Take::out_of_order); // not after the last
  for (std::uint32_t k = 1; k < TwistStream<float>::capacity; ++k) REQUIRE(s.push(0, 0, k * 1000, {}, 0) == Take::taken);
  CHECK(s.free() == 0);
  CHECK(s.push(0, 0, 99000, {}, 0) == Take::full);
  // ticks spend rows and make room
  BodyTwist<float> w;
  REQUIRE(s.at_tick(10500, w));
  CHECK(s.free() == 10);
  // a row whose time has passed on the board's clock is taken, and counted late
  REQUIRE(s.push(50000, 0, 40000, {}, 0) == Take::taken);
  CHECK(s.late() == 1);
  // a new stream starts over
  REQUIRE(s.push(60000, 80000, 0, {1, 0, 0}, mainboard::twist_stream_first | mainboard::twist_stream_last) == Take::taken);
  CHECK(s.free() == TwistStream<float>::capacity - 1);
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
} // namespace

TEST_CASE("twist stream through the main board: rows answered with its state, driven on its clock, a lost answer not taken twice") {
  using leg_bus_test::Host;
  using leg_bus_test::Robot;
  using rigfw::LinkResult;
  using rigfw::MessageId;
  Robot r;
  Host h(r);
  const std::size_t main = h.add(rigfw::main_board_address);
  REQUIRE(h.greet(main) == LinkResult::greeted);
  r.run_for(100'000);
  REQUIRE(h.ask(main, MessageId::twist_stream, row(0, 0.2f, 0, mainboard::twist_stream_first)).first == LinkResult::done);
  REQUIRE(h.payload.size() == 7);
  const auto stream_time = static_cast<std::int32_t>(rigfw::detail::get_u32(h.payload.data()));
  CHECK(stream_time < 0); // before the app's next tick
  CHECK(stream_time >= -40'000);
  CHECK(h.payload[4] == TwistStream<float>::capacity - 1);
  // the answer to the second row lost: the host sends it again, the board takes it once
  h.lose_next_answer = true;
  const auto second = row(200'000, 0.2f, 0.5f, 0);
  std::uint8_t wire[rigfw::max_wire_bytes];
  const std::size_t n = h.ends[main].request(MessageId::twist_stream, second.data(), 17, true, wire);
  CHECK(h.exchange(main, wire, n, 20'000).first == LinkResult::none);
  const std::size_t again = h.ends[main].retry(wire);
  REQUIRE(h.exchange(main, wire, again).first == LinkResult::done);
  CHECK(h.payload[4] == TwistStream<float>::capacity - 2);
  REQUIRE(h.ask(main, MessageId::twist_stream, row(400'000, 0.0f, 0.0f, mainboard::twist_stream_last)).first == LinkResult::done);
  // just after the app's tick at stream time 120 ms (its ticks every 40 ms from the origin): 60 %
  // of the way from the first row to the second
  const std::int32_t now_stream = static_cast<std::int32_t>(rigfw::detail::get_u32(h.payload.data()));
  r.run_for(static_cast<std::uint32_t>(120'000 - now_stream) + 1000);
  CHECK(r.main->app().telemetry().twist_ref.v == doctest::Approx(0.2f));
  CHECK(r.main->app().telemetry().twist_ref.omega == doctest::Approx(0.3f));
  // after the last row the robot is stopped, and the stream is over
  r.run_for(400'000);
  CHECK(r.main->app().telemetry().drive == mainboard::Drive::stop);
  CHECK_FALSE(r.main->twist_stream().active());
  // a twist that is not a number is refused
  REQUIRE(h.ask(main, MessageId::twist_stream, row(0, std::numeric_limits<float>::quiet_NaN(), 0, mainboard::twist_stream_first)).first == LinkResult::refused);
  CHECK(h.last_fault == rigfw::Fault::bad_payload);
}
