// The host's binary link (rig/bus/link_client.hpp) against a board's link end (rigfw/link_endpoint.hpp)
// served on a pty in a thread of its own: requests answered, retried through a lossy link and a
// restart of the board, each executed once; a silent board and a board of another schema. The
// timeouts are real (tens of ms); no timing is asserted. CI.
#include <doctest/doctest.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "rig/bus/link_client.hpp"
#include "rig/bus/served_port.hpp"
#include "rig/bus/transport.hpp"
#include "rig/io/error.hpp"
#include "rigfw/frame_decoder.hpp"
#include "rigfw/link_endpoint.hpp"
#include "support/seed.hpp"

using namespace rig::bus;
using rigfw::MessageId;

namespace {

constexpr std::uint8_t joint_address = rigfw::leg_board_address(2, 1);

// counts each command (a param_set's value) executed; echoes pings
struct Counting final : rigfw::LinkHandler {
  std::vector<int> executions = std::vector<int>(1000, 0);
  rigfw::LinkAnswer handle(MessageId id, const std::uint8_t* payload, std::uint8_t len, bool repeat, std::uint8_t* reply) override {
    rigfw::LinkAnswer a;
    if (id == MessageId::ping) {
      std::copy(payload, payload + len, reply);
      a.reply_id = MessageId::pong;
      a.reply_len = len;
    } else if (id == MessageId::param_set) {
      if (!repeat) ++executions.at(rigfw::detail::get_u32(payload + 2));
    } else {
      a.fault = rigfw::Fault::not_supported;
    }
    return a;
  }
};

// a board on a pty: its link end answers what arrives; frames are lost each way with `loss`
// (seeded), and the board restarts (a new end, a new session, its own HELLO) right after it
// executes command `restart_after`, before answering it
struct PtyBoard {
  std::unique_ptr<ServedPort> port = serve_port("pty");
  Counting handler;
  double loss = 0;
  int restart_after = -1;
  bool silent = false;
  bool other_schema = false; // reads the host's HELLO as of another schema
  std::atomic<bool> stop{false};
  std::thread thread;

  void start(std::uint64_t seed) {
    thread = std::thread([this, seed] { run(seed); });
  }
  //! Stops the board's thread (before its counts are read).
  void halt() {
    stop = true;
    if (thread.joinable()) thread.join();
  }
  ~PtyBoard() { halt(); }

  void run(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    auto end = std::make_unique<rigfw::LinkEndpoint>(joint_address, 0x0A01);
    rigfw::FrameDecoder decoder;
    char buffer[512];
    std::uint8_t out[rigfw::max_wire_bytes];
    bool restarted = false;
    while (!stop) {
      const std::size_t n = port->read_some(buffer, std::chrono::milliseconds(5));
      for (std::size_t k = 0; k < n; ++k) {
        if (decoder.push(static_cast<std::uint8_t>(buffer[k])) != rigfw::FrameStatus::ok || silent) continue;
        if (u(rng) < loss) continue; // lost on the way to the board
        rigfw::FrameHeader h = decoder.header();
        std::vector<std::uint8_t> payload(decoder.payload(), decoder.payload() + h.len);
        if (other_schema && h.msg_id == static_cast<std::uint8_t>(MessageId::hello)) payload[2] ^= 1; // the hash's low byte
        const std::size_t reply = end->receive(h, payload.data(), handler, out).reply_bytes;
        if (!restarted && restart_after >= 0 && handler.executions[static_cast<std::size_t>(restart_after)] == 1) {
          restarted = true;
          end = std::make_unique<rigfw::LinkEndpoint>(joint_address, 0x0A02);
          port->write(std::string_view(reinterpret_cast<const char*>(out), end->hello(rigfw::host_address, out)));
          continue;
        }
        if (reply > 0 && u(rng) >= loss) port->write(std::string_view(reinterpret_cast<const char*>(out), reply));
      }
    }
  }
};

std::vector<std::uint8_t> set_payload(std::uint32_t value) {
  std::vector<std::uint8_t> p(6, 0);
  rigfw::detail::put_u32(p.data() + 2, value);
  return p;
}

} // namespace

TEST_CASE("link client: greets the board, a ping's pong comes back with its bytes, a set is ACKed") {
  PtyBoard board;
  board.start(1);
  auto host = open_serial(board.port->where(), SerialSettings{});
  LinkClient link(*host, joint_address, LinkOptions{}, 0x3001);
  const std::vector<std::uint8_t> stamp{9, 8, 7, 6, 5};
  const LinkReply pong = link.call(MessageId::ping, stamp, "ping leg2.joint1");
  CHECK(pong.id == MessageId::pong);
  CHECK(pong.payload == stamp);
  CHECK(link.call(MessageId::param_set, set_payload(3), "set").id == MessageId::ack);
  CHECK(link.counters().greetings == 1);
  // a message the board does not take: refused, named
  try {
    link.call(MessageId::reset, {}, "reset leg2.joint1");
    FAIL("a refused request did not throw");
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::failed);
    CHECK(e.message() == "reset leg2.joint1: the board refused it: not_supported (detail 0)");
  }
  board.halt();
  CHECK(board.handler.executions[3] == 1);
}

TEST_CASE("link client: 10 % loss each way and a restart of the board: every command executed once or reported") {
  PtyBoard board;
  board.loss = 0.10;
  board.restart_after = 150;
  board.start(rig::test::seed());
  auto host = open_serial(board.port->where(), SerialSettings{});
  LinkClient link(*host, joint_address, LinkOptions{Millis(40), 10}, 0x3002);
  int reported = 0, reported_at = -1;
  for (int k = 0; k < 300; ++k) {
    try {
      link.call(MessageId::param_set, set_payload(static_cast<std::uint32_t>(k)), "set " + std::to_string(k));
    } catch (const rig::Error& e) {
      // only the command the board executed as it restarted, and only as executed at most once
      CHECK(e.message().find("executed at most once") != std::string::npos);
      ++reported;
      reported_at = k;
    }
  }
  board.halt();
  int twice = 0, never = 0;
  for (int k = 0; k < 300; ++k) {
    twice += board.handler.executions[static_cast<std::size_t>(k)] > 1;
    never += board.handler.executions[static_cast<std::size_t>(k)] == 0;
  }
  CHECK(twice == 0);
  CHECK(never == 0);
  CHECK(reported == 1);
  CHECK(reported_at == 150);
  CHECK(link.counters().restarts == 1);
  // losses were retried: more frames than one per request and greeting
  CHECK(link.counters().attempts > link.counters().requests + link.counters().greetings);
  MESSAGE(link.counters().requests << " requests, " << link.counters().attempts << " frames sent, "
                                   << link.counters().ignored << " late or repeated answers ignored");
}

TEST_CASE("link client: a silent board and a board of another schema are errors that say so") {
  {
    PtyBoard board;
    board.silent = true;
    board.start(1);
    auto host = open_serial(board.port->where(), SerialSettings{});
    LinkClient link(*host, joint_address, LinkOptions{Millis(20), 3}, 0x3003);
    try {
      link.call(MessageId::ping, {}, "ping");
      FAIL("a silent board did not throw");
    } catch (const rig::Error& e) {
      CHECK(e.code() == rig::Exit::failed);
      CHECK(e.message() == "no answer to HELLO from the board at " + board.port->where() + " (3 attempts, 20 ms each)");
    }
  }
  PtyBoard board;
  board.other_schema = true;
  board.start(1);
  auto host = open_serial(board.port->where(), SerialSettings{});
  LinkClient link(*host, joint_address, LinkOptions{Millis(50), 3}, 0x3004);
  try {
    link.greet();
    FAIL("another schema did not throw");
  } catch (const rig::Error& e) {
    CHECK(e.message().find("refused the HELLO: wrong_schema") != std::string::npos);
  }
}
