// The main board's telemetry (mainboard/telemetry_record.hpp): the record's layout read back as
// written, and the records on the host line at the rate asked, unasked, never taken for the
// answer of a request waiting with the same seq. CI.
#include <doctest/doctest.h>

#include <cstdint>
#include <vector>

#include "firmware/robot_boards.hpp"
#include "mainboard/telemetry_record.hpp"

TEST_CASE("telemetry record: every field read back as written") {
  mainboard::TelemetryRecord r;
  r.board_us = 0xDEADBEEF;
  for (int k = 0; k < 3; ++k) r.pose[k] = 0.5f + k, r.twist[k] = -1.25f * k, r.twist_ref[k] = 3.0f + k;
  r.drive = 2, r.fault_stop = 1;
  for (int l = 0; l < 4; ++l) {
    // every field its own value, so a field written in another's place shows
    r.leg[l] = {0.1f * l + 0.01f, 0.2f * l + 0.02f, -0.3f * l - 0.03f, 0.4f + l, {std::uint8_t(l), std::uint8_t(2 + l), std::uint8_t(7 + l)},
                {std::uint32_t(l) + 5u, 1000u + l, 0xFFFFFFF0u + l}};
  }
  std::uint8_t wire[mainboard::telemetry_record_bytes];
  REQUIRE(mainboard::put_telemetry(wire, r) == mainboard::telemetry_record_bytes);
  mainboard::TelemetryRecord back;
  REQUIRE(mainboard::get_telemetry(wire, sizeof wire, back));
  CHECK(back.board_us == r.board_us);
  for (int k = 0; k < 3; ++k) CHECK((back.pose[k] == r.pose[k] && back.twist[k] == r.twist[k] && back.twist_ref[k] == r.twist_ref[k]));
  CHECK((back.drive == 2 && back.fault_stop == 1));
  for (int l = 0; l < 4; ++l) {
    CHECK(back.leg[l].steer == r.leg[l].steer);
    CHECK(back.leg[l].wheel == r.leg[l].wheel);
    CHECK(back.leg[l].theta1 == r.leg[l].theta1);
    CHECK(back.leg[l].theta2 == r.leg[l].theta2);
    for (int b = 0; b < 3; ++b) {
      CHECK(back.leg[l].state[b] == r.leg[l].state[b]);
      CHECK(back.leg[l].at_us[b] == r.leg[l].at_us[b]);
    }
  }
  CHECK_FALSE(mainboard::get_telemetry(wire, sizeof wire - 1, back));
}

TEST_CASE("telemetry: records every period asked, unasked, while requests get their own answers") {
  using rigfw::LinkResult;
  using rigfw::MessageId;
  leg_bus_test::Robot r;
  leg_bus_test::Host h(r);
  const std::size_t main = h.add(rigfw::main_board_address);
  REQUIRE(h.greet(main) == LinkResult::greeted);
  r.run_for(200'000); // the boards started and reporting
  REQUIRE(h.ask(main, MessageId::telemetry_rate, {80, 0}).first == LinkResult::done); // 80 ms
  // the frames on the host line for a second, decoded here; pings meanwhile
  std::vector<mainboard::TelemetryRecord> records;
  std::vector<std::uint16_t> seqs;
  rigfw::FrameDecoder d;
  int pongs = 0;
  for (int k = 0; k < 50; ++k) {
    const std::string before = r.host_line.sent;
    r.host_line.sent.clear();
    for (char c : before)
      if (d.push(static_cast<std::uint8_t>(c)) == rigfw::FrameStatus::ok && d.header().msg_id == static_cast<std::uint8_t>(MessageId::telemetry)) {
        CHECK((d.header().flags & rigfw::flag_unasked) != 0);
        mainboard::TelemetryRecord rec;
        REQUIRE(mainboard::get_telemetry(d.payload(), d.header().len, rec));
        records.push_back(rec);
        seqs.push_back(d.header().seq);
      }
    // a ping whose answer the records around it must not stand in for
    const auto [got, us] = h.ask(main, MessageId::ping, {1, 2, 3});
    REQUIRE(got == LinkResult::done);
    CHECK(h.payload == std::vector<std::uint8_t>{1, 2, 3});
    ++pongs;
    r.run_for(20'000 - us % 20'000);
  }
  // the records that came during a ping went to the asking end (Host::read), which left them: only
  // those between pings are decoded here, at least one every other gap
  CHECK(pongs == 50);
  CHECK(records.size() >= 10);
  MESSAGE("telemetry: " << records.size() << " records seen between pings");
  // at the rate asked: records 80 ms apart on the board's clock, as many as their seqs say
  for (std::size_t k = 1; k < records.size(); ++k) {
    const std::uint32_t gap = records[k].board_us - records[k - 1].board_us;
    const std::uint16_t n = static_cast<std::uint16_t>(seqs[k] - seqs[k - 1]);
    CHECK(n >= 1);
    CHECK(gap == 80'000u * n);
  }
  for (const auto& rec : records)
    for (const auto& leg : rec.leg) CHECK(leg.state[1] == static_cast<std::uint8_t>(rigfw::BoardState::running));
  // rate 0: no more records
  REQUIRE(h.ask(main, MessageId::telemetry_rate, {0, 0}).first == LinkResult::done);
  r.host_line.sent.clear();
  r.run_for(300'000);
  int after = 0;
  for (char c : r.host_line.sent)
    if (d.push(static_cast<std::uint8_t>(c)) == rigfw::FrameStatus::ok && d.header().msg_id == static_cast<std::uint8_t>(MessageId::telemetry)) ++after;
  CHECK(after == 0);
}
