#pragma once
// For the tests of the whole robot's boards (main_board_test.cpp, ota_bus_test.cpp): the main board
// (mainboard/main_board.hpp), its four leg buses and twelve leg boards, stepped every 10 us of
// emulated time, and the host's end of the USB link, one asking end per peer, which can lose a
// request or an answer.
#include <doctest/doctest.h>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "firmware/leg_boards.hpp"
#include "mainboard/main_board.hpp"
#include "rigfw/frame_decoder.hpp"
#include "rigfw/link_requester.hpp"
#include "righost/half_duplex_bus.hpp"
#include "righost/host_io.hpp"

namespace leg_bus_test {

using rigfw::LinkResult;
using rigfw::MessageId;

constexpr int legs = 4;

struct Leg {
  righost::HalfDuplexBus bus;
  righost::HalfDuplexBus::Port& master_line;
  HipBoard hip;
  JointBoard joint1, joint2;
  Leg(std::uint32_t baud, std::uint8_t l)
      : bus(baud), master_line(bus.attach()), hip(bus.attach(), l), joint1(bus.attach(), l, 1), joint2(bus.attach(), l, 2) {}
  void run(std::uint32_t now_us) {
    hip.run(now_us);
    joint1.run(now_us);
    joint2.run(now_us);
  }
  [[nodiscard]] bool any_motor_on() const { return hip.motor_on() || joint1.motor_on() || joint2.motor_on(); }
};

struct Robot {
  mainboard::MainBoardConfig config;
  std::vector<std::unique_ptr<Leg>> leg;
  std::unique_ptr<mainboard::MainBoard<float>> main;
  righost::Serial host_line; // incoming: the host's bytes; sent: the main board's
  righal::Serial* lines[legs] = {};
  std::uint32_t now_us = 0;
  bool host_greeted = false;

  Robot() {
    for (std::uint8_t l = 0; l < legs; ++l) {
      leg.push_back(std::make_unique<Leg>(config.bus.baud, l));
      lines[l] = &leg.back()->master_line;
    }
    main = std::make_unique<mainboard::MainBoard<float>>(mainboard::Config<float>{}, config, 0x0A01, rigfw::OtaVersion{1, 2, 0});
    main->start(host_line);
  }
  void step() {
    now_us += 10;
    for (auto& l : leg) l->bus.advance(now_us);
    main->poll(now_us, host_line, lines);
    for (auto& l : leg) l->run(now_us);
  }
  void run_for(std::uint32_t us) {
    for (const std::uint32_t end = now_us + us; now_us < end;) step();
  }
  [[nodiscard]] bool any_motor_on() const {
    for (const auto& l : leg)
      if (l->any_motor_on()) return true;
    return false;
  }
};

// the host's end of the USB link: one asking end per peer (the main board, a leg board through it)
struct Host {
  Robot& r;
  std::vector<rigfw::LinkRequester> ends;
  std::vector<std::uint8_t> payload; // the last data reply's
  MessageId last_id = MessageId::ack; // and its id (ack for an ACK)
  rigfw::Fault last_fault = rigfw::Fault::none; // the last NACK's
  rigfw::FrameDecoder d;
  bool lose_next_request = false; // the next request never reaches the main board
  bool lose_next_answer = false;  // the next answer from the main board never reaches the host
  std::uint64_t bytes_written = 0;

  explicit Host(Robot& robot) : r(robot) {}
  std::size_t add(std::uint8_t peer) {
    ends.emplace_back(rigfw::host_address, peer, static_cast<std::uint16_t>(0x5000 + ends.size()));
    return ends.size() - 1;
  }
  void write(const std::uint8_t* wire, std::size_t n) {
    r.host_line.incoming.insert(r.host_line.incoming.end(), wire, wire + n);
    bytes_written += n;
  }
  // the main board's bytes so far, to the end they answer; the last result for `end`
  LinkResult read(std::size_t end) {
    LinkResult last = LinkResult::none;
    if (lose_next_answer && !r.host_line.sent.empty()) {
      lose_next_answer = false;
      r.host_line.sent.clear();
    }
    for (char c : r.host_line.sent)
      if (d.push(static_cast<std::uint8_t>(c)) == rigfw::FrameStatus::ok)
        for (std::size_t k = 0; k < ends.size(); ++k) {
          const rigfw::LinkResponse resp = ends[k].receive(d.header(), d.payload());
          if (k == end && resp.result != LinkResult::none) {
            last = resp.result;
            last_fault = resp.fault;
            last_id = resp.id;
            if (resp.payload != nullptr) payload.assign(resp.payload, resp.payload + resp.len);
          }
        }
    r.host_line.sent.clear();
    return last;
  }
  // sends (unless the link loses it), then steps the robot until the answer (or `limit_us`); the
  // answer and the time it took
  std::pair<LinkResult, std::uint32_t> exchange(std::size_t end, const std::uint8_t* wire, std::size_t n, std::uint32_t limit_us = 50'000) {
    if (lose_next_request) lose_next_request = false;
    else write(wire, n);
    const std::uint32_t at = r.now_us;
    while (r.now_us - at < limit_us) {
      r.step();
      const LinkResult got = read(end);
      if (got != LinkResult::none) return {got, r.now_us - at};
    }
    return {LinkResult::none, r.now_us - at};
  }
  LinkResult greet(std::size_t end) {
    std::uint8_t wire[rigfw::max_wire_bytes];
    return exchange(end, wire, ends[end].hello(wire)).first;
  }
  std::pair<LinkResult, std::uint32_t> ask(std::size_t end, MessageId id, const std::vector<std::uint8_t>& p = {}) {
    std::uint8_t wire[rigfw::max_wire_bytes];
    return exchange(end, wire, ends[end].request(id, p.data(), static_cast<std::uint8_t>(p.size()), true, wire));
  }
  // the emergency stop to every board, in the session of `end` (nobody answers it)
  void broadcast_stop(std::size_t end) {
    const rigfw::FrameHeader stop{rigfw::wire_version, 0, ends[end].session(), 0, rigfw::broadcast_address, rigfw::host_address,
                                  static_cast<std::uint8_t>(MessageId::emergency_stop), 0};
    std::uint8_t wire[rigfw::max_wire_bytes];
    write(wire, rigfw::encode_frame(stop, nullptr, wire));
  }
  void send_without_answer(std::size_t end, MessageId id, const std::vector<std::uint8_t>& p = {}) {
    std::uint8_t wire[rigfw::max_wire_bytes];
    write(wire, ends[end].request(id, p.data(), static_cast<std::uint8_t>(p.size()), false, wire));
  }
};

} // namespace leg_bus_test
