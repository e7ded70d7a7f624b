// The two ends of a link, as the boards and the host run them (rigfw/link_endpoint.hpp,
// rigfw/link_requester.hpp): sessions, answers matched by seq, retries executed once, broadcasts
// and the emergency stop; then 10^4 commands over a lossy link across restarts of either side.
// CI.
#include <doctest/doctest.h>

#include <memory>
#include <random>
#include <vector>

#include "rigfw/bus_address.hpp"
#include "rigfw/frame.hpp"
#include "rigfw/frame_decoder.hpp"
#include "rigfw/link_endpoint.hpp"
#include "rigfw/link_requester.hpp"
#include "support/seed.hpp"

using rigfw::Fault;
using rigfw::LinkEvent;
using rigfw::LinkResult;
using rigfw::MessageId;

namespace {

constexpr uint8_t board_address = rigfw::leg_board_address(2, 1);

// a board's handler: counts each command (a param_set's value) executed, echoes pings, answers
// param_get with the last value set, refuses param_set of index 9 as out of range
struct CountingHandler final : rigfw::LinkHandler {
  std::vector<int>* executions = nullptr;
  int handled = 0, repeats = 0, stops = 0;
  uint32_t last_value = 0;

  rigfw::LinkAnswer handle(MessageId id, const uint8_t* payload, uint8_t len, bool repeat, uint8_t* reply) override {
    ++handled;
    repeats += repeat;
    rigfw::LinkAnswer a;
    switch (id) {
      case MessageId::ping:
        for (uint8_t k = 0; k < len; ++k) reply[k] = payload[k];
        a.reply_id = MessageId::pong;
        a.reply_len = len;
        return a;
      case MessageId::param_set: {
        if (rigfw::detail::get_u16(payload) == 9) {
          a.fault = Fault::out_of_range;
          a.detail = 9;
          return a;
        }
        if (repeat) return a;
        last_value = rigfw::detail::get_u32(payload + 2);
        if (executions != nullptr) ++executions->at(last_value);
        return a;
      }
      case MessageId::param_get:
        reply[0] = payload[0];
        reply[1] = payload[1];
        reply[2] = 0;
        rigfw::detail::put_u32(reply + 3, last_value);
        a.reply_id = MessageId::param_value;
        a.reply_len = 7;
        return a;
      case MessageId::emergency_stop: ++stops; return a;
      default: a.fault = Fault::not_supported; return a;
    }
  }
};

// one frame's wire bytes decoded back (the decoder is how either end takes them)
struct Decoded {
  rigfw::FrameHeader h;
  std::vector<uint8_t> payload;
};
Decoded decode(const uint8_t* wire, size_t n) {
  rigfw::FrameDecoder d;
  for (size_t k = 0; k < n; ++k)
    if (d.push(wire[k]) == rigfw::FrameStatus::ok) return {d.header(), std::vector<uint8_t>(d.payload(), d.payload() + d.header().len)};
  FAIL("no frame in the bytes");
  return {};
}

// a frame from the host, as any sender would build it
Decoded frame(MessageId id, std::vector<uint8_t> payload, uint16_t session, uint16_t seq, uint8_t dst = board_address,
              uint8_t flags = rigfw::flag_ack_wanted) {
  rigfw::FrameHeader h;
  h.flags = flags;
  h.session = session;
  h.seq = seq;
  h.dst = dst;
  h.src = rigfw::host_address;
  h.msg_id = static_cast<uint8_t>(id);
  h.len = static_cast<uint8_t>(payload.size());
  return {h, std::move(payload)};
}

std::vector<uint8_t> hello_payload(uint16_t session, uint16_t next_seq, uint32_t hash = rigfw::schema_hash) {
  std::vector<uint8_t> p(rigfw::hello_bytes);
  rigfw::put_hello({rigfw::schema_version, hash, session, 0, next_seq}, p.data());
  return p;
}

std::vector<uint8_t> set_payload(uint16_t index, uint32_t value) {
  std::vector<uint8_t> p(6);
  rigfw::detail::put_u16(p.data(), index);
  rigfw::detail::put_u32(p.data() + 2, value);
  return p;
}

// the board's answer to one frame: its receipt and the frame it sent back, if any
struct Exchange {
  rigfw::LinkReceipt receipt;
  Decoded reply;
};
Exchange send(rigfw::LinkEndpoint& board, CountingHandler& handler, const Decoded& f) {
  uint8_t out[rigfw::max_wire_bytes];
  Exchange e;
  e.receipt = board.receive(f.h, f.payload.data(), handler, out);
  if (e.receipt.reply_bytes > 0) e.reply = decode(out, e.receipt.reply_bytes);
  return e;
}
rigfw::Reply reply_of(const Exchange& e) {
  rigfw::Reply r;
  REQUIRE(rigfw::get_reply(e.reply.payload.data(), e.reply.payload.size(), r));
  return r;
}

} // namespace

TEST_CASE("link endpoint: nothing is executed before a HELLO of this schema; then each request once") {
  rigfw::LinkEndpoint board(board_address, 0x0500);
  CountingHandler handler;

  // before any HELLO: NACK no_session, naming the frame
  Exchange e = send(board, handler, frame(MessageId::param_set, set_payload(1, 5), 0x2000, 0));
  CHECK(e.receipt.event == LinkEvent::refused);
  CHECK(e.reply.h.msg_id == static_cast<uint8_t>(MessageId::nack));
  CHECK(reply_of(e).fault == Fault::no_session);
  CHECK(reply_of(e).session == 0x2000);
  CHECK(handler.handled == 0);

  // a HELLO of another schema is refused; of this one, answered with the board's own
  e = send(board, handler, frame(MessageId::hello, hello_payload(0x2000, 10, rigfw::schema_hash ^ 1), 0x2000, 10));
  CHECK(reply_of(e).fault == Fault::wrong_schema);
  CHECK_FALSE(board.has_session());
  e = send(board, handler, frame(MessageId::hello, hello_payload(0x2000, 10), 0x2000, 10));
  CHECK(e.receipt.event == LinkEvent::greeted);
  rigfw::Hello theirs;
  REQUIRE(rigfw::get_hello(e.reply.payload.data(), e.reply.payload.size(), theirs));
  CHECK(theirs.session == 0x0500);
  CHECK(theirs.peer_session == 0x2000);
  CHECK(e.reply.h.dst == rigfw::host_address);
  CHECK(e.reply.h.src == board_address);

  // a request: executed, ACKed; its retry answered again, not executed
  e = send(board, handler, frame(MessageId::param_set, set_payload(1, 5), 0x2000, 10));
  CHECK(e.receipt.event == LinkEvent::executed);
  CHECK(e.reply.h.msg_id == static_cast<uint8_t>(MessageId::ack));
  CHECK(reply_of(e).seq == 10);
  e = send(board, handler, frame(MessageId::param_set, set_payload(1, 5), 0x2000, 10, board_address, rigfw::flag_ack_wanted | rigfw::flag_retry));
  CHECK(e.receipt.event == LinkEvent::repeated);
  CHECK(e.reply.h.msg_id == static_cast<uint8_t>(MessageId::ack));
  CHECK(handler.repeats == 1);
  CHECK(handler.last_value == 5);

  // the handler's refusal, with its detail; its repeat refused again without the handler
  e = send(board, handler, frame(MessageId::param_set, set_payload(9, 1), 0x2000, 11));
  CHECK(reply_of(e).fault == Fault::out_of_range);
  CHECK(reply_of(e).detail == 9);
  const int handled = handler.handled;
  e = send(board, handler, frame(MessageId::param_set, set_payload(9, 1), 0x2000, 11));
  CHECK(reply_of(e).fault == Fault::out_of_range);
  CHECK(handler.handled == handled);

  // a seq from before the HELLO, another session, or another sender: refused
  CHECK(reply_of(send(board, handler, frame(MessageId::param_set, set_payload(1, 6), 0x2000, 9))).fault == Fault::stale_seq);
  CHECK(reply_of(send(board, handler, frame(MessageId::param_set, set_payload(1, 6), 0x1FFF, 12))).fault == Fault::stale_session);
  Decoded other = frame(MessageId::param_set, set_payload(1, 6), 0x2000, 12);
  other.h.src = rigfw::main_board_address;
  CHECK(reply_of(send(board, handler, other)).fault == Fault::no_session);
  CHECK(handler.last_value == 5);
}

TEST_CASE("link endpoint: the schema's checks, data replies by seq, ACKs only when asked, other addresses ignored") {
  rigfw::LinkEndpoint board(board_address, 7);
  CountingHandler handler;
  send(board, handler, frame(MessageId::hello, hello_payload(0x30, 0), 0x30, 0));

  // an id the table does not hold, a length outside its bounds
  Decoded unknown = frame(MessageId::ping, {}, 0x30, 0);
  unknown.h.msg_id = 0x7A;
  CHECK(reply_of(send(board, handler, unknown)).fault == Fault::unknown_message);
  CHECK(reply_of(send(board, handler, frame(MessageId::param_set, {1, 2, 3}, 0x30, 0))).fault == Fault::bad_payload);
  CHECK(handler.handled == 0);

  // a query's answer is its data reply, carrying the request's seq
  Exchange e = send(board, handler, frame(MessageId::ping, {1, 2, 3, 4}, 0x30, 0));
  CHECK(e.reply.h.msg_id == static_cast<uint8_t>(MessageId::pong));
  CHECK(e.reply.h.seq == 0);
  CHECK(e.reply.h.session == 7);
  CHECK(e.reply.payload == std::vector<uint8_t>{1, 2, 3, 4});

  // an action without flag_ack_wanted (a streamed reference): executed, not answered
  e = send(board, handler, frame(MessageId::param_set, set_payload(1, 8), 0x30, 1, board_address, 0));
  CHECK(e.receipt.event == LinkEvent::executed);
  CHECK(e.receipt.reply_bytes == 0);
  CHECK(handler.last_value == 8);
  // a message this board does not take
  CHECK(reply_of(send(board, handler, frame(MessageId::reset, {}, 0x30, 2))).fault == Fault::not_supported);

  // a frame for the next board on the bus is not this board's
  e = send(board, handler, frame(MessageId::param_set, set_payload(1, 9), 0x30, 3, rigfw::leg_board_address(2, 2)));
  CHECK(e.receipt.event == LinkEvent::ignored);
  CHECK(e.receipt.reply_bytes == 0);
  CHECK(handler.last_value == 8);
}

TEST_CASE("link endpoint: two peers at once (the main board and the host through it), each its own session and seqs") {
  rigfw::LinkEndpoint board(board_address, 7);
  CountingHandler handler;
  const auto from = [](Decoded f, uint8_t src) {
    f.h.src = src;
    return f;
  };
  constexpr uint8_t main = rigfw::main_board_address, host = rigfw::host_address, third = rigfw::bus_address(0, 2);
  CHECK(send(board, handler, from(frame(MessageId::hello, hello_payload(0x50, 100), 0x50, 99), main)).receipt.event == LinkEvent::greeted);
  CHECK(send(board, handler, from(frame(MessageId::hello, hello_payload(0x60, 0), 0x60, 0), host)).receipt.event == LinkEvent::greeted);
  CHECK(board.has_session_with(main));
  CHECK(board.has_session_with(host));
  // the same seq from each: both new, each executed once; each one's repeat answered, not executed
  CHECK(send(board, handler, from(frame(MessageId::param_set, set_payload(1, 1), 0x50, 100), main)).receipt.event == LinkEvent::executed);
  CHECK(send(board, handler, from(frame(MessageId::param_set, set_payload(1, 2), 0x60, 100), host)).receipt.event == LinkEvent::executed);
  CHECK(send(board, handler, from(frame(MessageId::param_set, set_payload(1, 1), 0x50, 100), main)).receipt.event == LinkEvent::repeated);
  CHECK(send(board, handler, from(frame(MessageId::param_set, set_payload(1, 2), 0x60, 100), host)).receipt.event == LinkEvent::repeated);
  CHECK(handler.handled - handler.repeats == 2);
  // one peer's session is not the other's
  CHECK(reply_of(send(board, handler, from(frame(MessageId::ping, {}, 0x50, 101), host))).fault == Fault::stale_session);
  // a third peer takes the place of the one that greeted longest ago (the main board here)
  CHECK(send(board, handler, from(frame(MessageId::hello, hello_payload(0x70, 0), 0x70, 0), third)).receipt.event == LinkEvent::greeted);
  CHECK_FALSE(board.has_session_with(main));
  CHECK(board.has_session_with(host));
  CHECK(reply_of(send(board, handler, from(frame(MessageId::ping, {}, 0x50, 102), main))).fault == Fault::no_session);
  CHECK(send(board, handler, from(frame(MessageId::ping, {}, 0x60, 101), host)).reply.h.msg_id == static_cast<uint8_t>(MessageId::pong));
}

TEST_CASE("link endpoint: a broadcast stop with any seq leaves the sender's window where it was") {
  rigfw::LinkEndpoint board(board_address, 7);
  CountingHandler handler;
  // far into the seq space (400 s of a 100 Hz schedule), then stops numbered from 0 and from half a
  // wrap ahead, as a master that counts its stops apart from its polls sends them
  send(board, handler, frame(MessageId::hello, hello_payload(0x44, 40000), 0x44, 39999));
  CHECK(send(board, handler, frame(MessageId::param_set, set_payload(1, 1), 0x44, 40000)).receipt.event == LinkEvent::executed);
  for (const uint16_t seq : {uint16_t{0}, uint16_t{7232}, uint16_t{40001 + 20000}}) {
    CAPTURE(seq);
    const Exchange e = send(board, handler, frame(MessageId::emergency_stop, {}, 0x44, seq, rigfw::broadcast_address));
    CHECK(e.receipt.event == LinkEvent::executed);
    CHECK(e.receipt.reply_bytes == 0);
  }
  CHECK(handler.stops == 3);
  const Exchange next = send(board, handler, frame(MessageId::param_set, set_payload(1, 2), 0x44, 40001));
  CHECK(next.receipt.event == LinkEvent::executed);
  CHECK(handler.last_value == 2);
}

TEST_CASE("link endpoint: a broadcast is executed and never answered; the emergency stop whatever its session") {
  rigfw::LinkEndpoint board(board_address, 7);
  CountingHandler handler;
  // no session at all: the stop is executed, and the sender told of the missing session
  Exchange e = send(board, handler, frame(MessageId::emergency_stop, {}, 0x44, 0));
  CHECK(handler.stops == 1);
  CHECK(reply_of(e).fault == Fault::no_session);
  // broadcast to every board, and to every board of leg 2: executed, silent
  e = send(board, handler, frame(MessageId::emergency_stop, {}, 0x44, 1, rigfw::broadcast_address));
  CHECK(handler.stops == 2);
  CHECK(e.receipt.reply_bytes == 0);
  send(board, handler, frame(MessageId::hello, hello_payload(0x44, 2), 0x44, 2));
  e = send(board, handler, frame(MessageId::param_set, set_payload(1, 3), 0x44, 2, rigfw::bus_address(3, rigfw::every)));
  CHECK(e.receipt.event == LinkEvent::executed);
  CHECK(e.receipt.reply_bytes == 0);
  CHECK(handler.last_value == 3);
  // a refused broadcast is silent too
  e = send(board, handler, frame(MessageId::param_set, set_payload(1, 4), 0x43, 3, rigfw::broadcast_address));
  CHECK(e.receipt.event == LinkEvent::refused);
  CHECK(e.receipt.reply_bytes == 0);
  // a broadcast to leg 1's bus is not for leg 2's board
  CHECK(send(board, handler, frame(MessageId::emergency_stop, {}, 0x44, 4, rigfw::bus_address(2, rigfw::every))).receipt.event ==
        LinkEvent::ignored);
  CHECK(handler.stops == 2);
  // a stop with a seq from before the HELLO, and a stop repeated: executed each time, as new
  e = send(board, handler, frame(MessageId::emergency_stop, {}, 0x44, 1));
  CHECK(handler.stops == 3);
  CHECK(reply_of(e).fault == Fault::stale_seq);
  send(board, handler, frame(MessageId::emergency_stop, {}, 0x44, 5));
  e = send(board, handler, frame(MessageId::emergency_stop, {}, 0x44, 5));
  CHECK(e.receipt.event == LinkEvent::repeated);
  CHECK(e.reply.h.msg_id == static_cast<uint8_t>(MessageId::ack));
  CHECK(handler.stops == 5);
  CHECK(handler.repeats == 0); // the handler was never told a stop is a repeat
}

namespace {

// both ends in memory, every frame through its wire bytes and a decoder
struct Pair {
  rigfw::LinkRequester host{rigfw::host_address, board_address, 0x2001, 65530}; // seqs wrap within the test
  rigfw::LinkEndpoint board{board_address, 0x0101};
  CountingHandler handler;
  rigfw::FrameDecoder to_board, to_host;

  // the bytes to the board; the host's view of what came back
  rigfw::LinkResponse carry(const uint8_t* wire, size_t n, std::vector<uint8_t>* reply_payload = nullptr) {
    uint8_t out[rigfw::max_wire_bytes];
    size_t back = 0;
    for (size_t k = 0; k < n; ++k)
      if (to_board.push(wire[k]) == rigfw::FrameStatus::ok) back = board.receive(to_board.header(), to_board.payload(), handler, out).reply_bytes;
    rigfw::LinkResponse r;
    for (size_t k = 0; k < back; ++k)
      if (to_host.push(out[k]) == rigfw::FrameStatus::ok) {
        r = host.receive(to_host.header(), to_host.payload());
        if (reply_payload != nullptr && r.payload != nullptr) reply_payload->assign(r.payload, r.payload + r.len);
      }
    return r;
  }
};

} // namespace

TEST_CASE("link requester: greets, matches answers by seq across the wrap, retries with the same seq") {
  Pair p;
  uint8_t w[rigfw::max_wire_bytes];
  CHECK(p.carry(w, p.host.hello(w)).result == LinkResult::greeted);
  CHECK(p.host.greeted());
  CHECK(p.host.peer_session() == 0x0101);

  for (uint32_t k = 0; k < 10; ++k) { // seqs 65530..65535, 0..3
    const auto set = set_payload(1, k);
    const Decoded sent = decode(w, p.host.request(MessageId::param_set, set.data(), 6, true, w));
    CHECK(p.host.waiting());
    // the board executes the first attempt, its answer is lost; the retry is answered
    p.board.receive(sent.h, sent.payload.data(), p.handler, w);
    const size_t r = p.host.retry(w);
    const Decoded again = decode(w, r);
    CHECK((again.h.flags & rigfw::flag_retry) != 0);
    CHECK(again.h.seq == sent.h.seq);
    CHECK(p.carry(w, r).result == LinkResult::done);
    CHECK_FALSE(p.host.waiting());
    CHECK(p.handler.last_value == k);
  }
  CHECK(p.handler.repeats == 10);

  // a query's data reply
  const uint8_t index[2] = {1, 0};
  std::vector<uint8_t> value;
  CHECK(p.carry(w, p.host.request(MessageId::param_get, index, 2, true, w), &value).result == LinkResult::done);
  REQUIRE(value.size() == 7);
  CHECK(rigfw::detail::get_u32(value.data() + 3) == 9);

  // a request sent without wanting an answer (a streamed reference) leaves the waiting one waiting
  const Decoded waiting = decode(w, p.host.request(MessageId::param_get, index, 2, true, w));
  const auto streamed = set_payload(1, 11);
  const Decoded fire_and_forget = decode(w, p.host.request(MessageId::param_set, streamed.data(), 6, false, w));
  CHECK(p.host.waiting());
  uint8_t streamed_reply[rigfw::max_wire_bytes];
  CHECK(p.board.receive(fire_and_forget.h, fire_and_forget.payload.data(), p.handler, streamed_reply).reply_bytes == 0);
  const Decoded value_reply = decode(streamed_reply, p.board.receive(waiting.h, waiting.payload.data(), p.handler, streamed_reply).reply_bytes);
  CHECK(p.host.receive(value_reply.h, value_reply.payload.data()).result == LinkResult::done);

  // an answer that comes after the host gave up on its request is not taken for the next one
  Decoded given_up = decode(w, p.host.request(MessageId::param_get, index, 2, true, w));
  uint8_t late[rigfw::max_wire_bytes];
  const size_t late_len = p.board.receive(given_up.h, given_up.payload.data(), p.handler, late).reply_bytes;
  p.host.give_up();
  const Decoded next = decode(w, p.host.request(MessageId::ping, index, 2, true, w));
  const Decoded stale = decode(late, late_len);
  CHECK(p.host.receive(stale.h, stale.payload.data()).result == LinkResult::none);
  CHECK(p.host.waiting());
  uint8_t answer[rigfw::max_wire_bytes];
  const Decoded pong = decode(answer, p.board.receive(next.h, next.payload.data(), p.handler, answer).reply_bytes);
  const rigfw::LinkResponse r = p.host.receive(pong.h, pong.payload.data());
  CHECK(r.result == LinkResult::done);
  CHECK(r.id == MessageId::pong);
}

TEST_CASE("link requester: a restarted board's request is uncertain after an unanswered attempt, else sent again") {
  Pair p;
  uint8_t w[rigfw::max_wire_bytes];
  p.carry(w, p.host.hello(w));
  const auto set = set_payload(1, 1);

  // executed, then the board restarts before answering; the retry meets the new board
  size_t n = p.host.request(MessageId::param_set, set.data(), 6, true, w);
  p.carry(w, n); // answered: fine
  n = p.host.request(MessageId::param_set, set_payload(1, 2).data(), 6, true, w);
  Decoded first = decode(w, n);
  p.board.receive(first.h, first.payload.data(), p.handler, w); // executed, answer lost
  p.board = rigfw::LinkEndpoint(board_address, rigfw::next_session(0x0101));
  rigfw::LinkResponse r = p.carry(w, p.host.retry(w));
  CHECK(r.result == LinkResult::uncertain);
  CHECK_FALSE(p.host.greeted());
  CHECK(p.handler.last_value == 2);

  // greeted again; a request refused at its first attempt by a board that restarted was never executed
  CHECK(p.carry(w, p.host.hello(w)).result == LinkResult::greeted);
  p.board = rigfw::LinkEndpoint(board_address, 0x0103);
  r = p.carry(w, p.host.request(MessageId::param_set, set_payload(1, 3).data(), 6, true, w));
  CHECK(r.result == LinkResult::not_executed);
  CHECK(p.handler.last_value == 2);

  // the board's own HELLO at its start tells the host too
  CHECK(p.carry(w, p.host.hello(w)).result == LinkResult::greeted);
  p.board = rigfw::LinkEndpoint(board_address, 0x0104);
  Decoded announce = decode(w, p.board.hello(rigfw::host_address, w));
  CHECK(p.host.receive(announce.h, announce.payload.data()).result == LinkResult::restarted);
  CHECK_FALSE(p.host.greeted());
}

namespace {

// the simulated link: whole frames lost or doubled, seeded; what arrives goes through a decoder
struct Lossy {
  std::mt19937_64 rng;
  double loss;
  double doubled;
  long sent = 0, lost = 0;
  // the wire bytes delivered for the frames in `wire`: each none, once or twice
  std::vector<uint8_t> carry(const std::vector<uint8_t>& wire) {
    std::vector<uint8_t> out;
    std::uniform_real_distribution<double> u(0, 1);
    for (size_t at = 0; at < wire.size();) {
      size_t end = at;
      while (wire[end] != rigfw::frame_delimiter) ++end;
      ++end;
      ++sent;
      if (u(rng) < loss) ++lost;
      else for (int copies = u(rng) < doubled ? 2 : 1; copies > 0; --copies) out.insert(out.end(), wire.begin() + at, wire.begin() + end);
      at = end;
    }
    return out;
  }
};

// what the host made of one command
enum class Outcome { acked, uncertain };

// a board: its endpoint (new at each restart, with a session of its own) and its handler, whose
// count of executions per command the test keeps across restarts
struct LossyBoard {
  rigfw::LinkEndpoint end;
  CountingHandler handler;
  rigfw::FrameDecoder decoder;
  LossyBoard(uint16_t session, std::vector<int>& executions) : end(board_address, session) { handler.executions = &executions; }
  // the wire bytes it answers with
  std::vector<uint8_t> receive(const std::vector<uint8_t>& bytes) {
    std::vector<uint8_t> out;
    uint8_t w[rigfw::max_wire_bytes];
    for (uint8_t b : bytes)
      if (decoder.push(b) == rigfw::FrameStatus::ok) {
        const size_t n = end.receive(decoder.header(), decoder.payload(), handler, w).reply_bytes;
        out.insert(out.end(), w, w + n);
      }
    return out;
  }
};

// the host: LinkRequester with a retry on each timeout (emulated: 1 ms a frame each way, 10 ms a
// timeout); a restarted board is greeted again; a command it refused unseen is sent anew
struct LossyHost {
  rigfw::LinkRequester end;
  rigfw::FrameDecoder decoder;
  long attempts = 0, time_ms = 0;
  explicit LossyHost(uint16_t session) : end(rigfw::host_address, board_address, session) {}

  // the results of the frames that came back
  std::vector<rigfw::LinkResponse> take(const std::vector<uint8_t>& bytes) {
    std::vector<rigfw::LinkResponse> rs;
    for (uint8_t b : bytes)
      if (decoder.push(b) == rigfw::FrameStatus::ok) rs.push_back(end.receive(decoder.header(), decoder.payload()));
    return rs;
  }

  bool hello(std::unique_ptr<LossyBoard>& board, Lossy& out, Lossy& back) {
    uint8_t w[rigfw::max_wire_bytes];
    for (int attempt = 0; attempt < 100; ++attempt) {
      const size_t n = end.hello(w);
      time_ms += 2;
      for (const auto& r : take(back.carry(board->receive(out.carry({w, w + n})))))
        if (r.result == LinkResult::greeted) return true;
      time_ms += 10;
    }
    return false;
  }

  template <class Between>
  Outcome command(uint32_t number, std::unique_ptr<LossyBoard>& board, Lossy& out, Lossy& back, Between between) {
    uint8_t w[rigfw::max_wire_bytes];
    const auto set = set_payload(0, number);
    size_t n = end.request(MessageId::param_set, set.data(), 6, true, w);
    bool resend = false; // the next attempt is a retry of this request
    for (int attempt = 0; attempt < 200; ++attempt) {
      if (resend) n = end.retry(w);
      resend = true;
      ++attempts;
      time_ms += 2;
      std::vector<uint8_t> replies = board->receive(out.carry({w, w + n}));
      if (between()) {
        // the board restarted before its answer went out; the new one announces itself
        uint8_t hello_frame[rigfw::max_wire_bytes];
        replies.assign(hello_frame, hello_frame + board->end.hello(rigfw::host_address, hello_frame));
      }
      for (const auto& r : take(back.carry(replies))) {
        switch (r.result) {
          case LinkResult::done: return Outcome::acked;
          case LinkResult::uncertain: REQUIRE(hello(board, out, back)); return Outcome::uncertain;
          case LinkResult::not_executed:
            // refused unseen by a restarted board: greeted, then sent anew with a new seq
            REQUIRE(hello(board, out, back));
            n = end.request(MessageId::param_set, set.data(), 6, true, w);
            resend = false;
            break;
          case LinkResult::restarted: REQUIRE(hello(board, out, back)); break;
          case LinkResult::refused: FAIL("command " << number << " refused: " << rigfw::fault_name(r.fault)); break;
          default: break;
        }
      }
      if (resend) time_ms += 10; // the timeout before the retry
    }
    FAIL("command " << number << " got no answer in 200 attempts");
    return Outcome::uncertain;
  }
};

} // namespace

TEST_CASE("link: 10^4 commands, 10 % loss each way, restarts of board and host: none executed twice") {
  const uint64_t seed = rig::test::seed();
  const int commands = 10000;
  std::vector<int> executions(commands, 0);
  Lossy out{std::mt19937_64(seed), 0.10, 0.05};
  Lossy back{std::mt19937_64(seed + 1), 0.10, 0.05};
  auto board = std::make_unique<LossyBoard>(0x0101, executions);
  long repeats = 0;
  LossyHost host(0x2001);
  REQUIRE(host.hello(board, out, back));

  std::mt19937_64 when(seed + 2);
  const int board_restart_at = 4000 + static_cast<int>(when() % 2000); // a command in the middle
  const int host_restart_at = 7000;
  std::vector<Outcome> outcome(commands);
  for (int k = 0; k < commands; ++k) {
    bool restarted = false;
    const auto between = [&] {
      // the board restarts once it has executed command board_restart_at, before answering
      if (k != board_restart_at || restarted || executions[static_cast<size_t>(k)] == 0) return false;
      restarted = true;
      repeats += board->handler.repeats;
      board = std::make_unique<LossyBoard>(rigfw::next_session(board->end.session()), executions);
      return true;
    };
    if (k == host_restart_at) {
      // a new host run: a fresh session, its own seqs from 0 again, and a HELLO
      const uint16_t next = rigfw::next_session(host.end.session());
      host = LossyHost(next);
      REQUIRE(host.hello(board, out, back));
    }
    outcome[static_cast<size_t>(k)] = host.command(static_cast<uint32_t>(k), board, out, back, between);
  }
  repeats += board->handler.repeats;

  int twice = 0, acked_not_once = 0, uncertain = 0;
  for (int k = 0; k < commands; ++k) {
    const int e = executions[static_cast<size_t>(k)];
    twice += e > 1;
    if (outcome[static_cast<size_t>(k)] == Outcome::acked) acked_not_once += e != 1;
    else ++uncertain;
  }
  CHECK(twice == 0);
  CHECK(acked_not_once == 0);
  // only the command outstanding when the board restarted is uncertain: the old board executed
  // it and never answered, and the new one did not execute it again
  CHECK(uncertain == 1);
  CHECK(outcome[static_cast<size_t>(board_restart_at)] == Outcome::uncertain);
  CHECK(executions[static_cast<size_t>(board_restart_at)] == 1);
  CHECK(repeats > 100); // repeats came and were answered, not executed
  MESSAGE(out.sent << " frames out (" << out.lost << " lost), " << back.sent << " back (" << back.lost << " lost), "
                   << host.attempts << " attempts in the last run, " << uncertain << " uncertain, " << repeats
                   << " repeats answered, emulated " << host.time_ms << " ms (last run)");
}
