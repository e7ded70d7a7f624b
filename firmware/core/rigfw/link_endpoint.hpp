#pragma once
// The answering end of a link (doc/design.md, Sessions and retries): a joint or hip board on its
// leg bus, the main board on the host's link. A good frame in (from rigfw/frame_decoder.hpp), at
// most one frame out. It keeps, for each of up to max_link_peers peers that greeted it (on a leg
// bus: the main board, and the host through the main board's routing), that peer's session and
// seq window (rigfw/seq_window.hpp); a HELLO from a further peer takes the place of the one that
// greeted longest ago. It checks every request against the schema's table
// (rigfw/message_ids.hpp), hands what it admits to the board's handler once, and answers:
//   HELLO            with its own HELLO (or NACK wrong_schema): the session opens
//   a query          with the handler's data reply (pong, param_value, identity, ...)
//   an action        with ACK when the frame asks for one (flag_ack_wanted), else nothing
//   a refusal        with NACK and its fault: an unknown id, a bad length, no session, a stale
//                    session or seq, or the handler's own fault
//   a repeat         (a seq already executed) as the first time, without executing it again
// A broadcast (the bus or node nibble 15) is executed and never answered, as the boards of a bus
// would answer at once. The emergency stop is executed whatever its session and seq, a repeat
// too, and then answered as any request: stopping is always safe and never harmful twice; a
// broadcast stop touches no window. Frames for another address are not this end's business
// (the main board routes them; rigfw/bus_address.hpp).
#include <stddef.h>
#include <stdint.h>

#include "rigfw/bus_address.hpp"
#include "rigfw/frame.hpp"
#include "rigfw/link_messages.hpp"
#include "rigfw/message_ids.hpp"
#include "rigfw/seq_window.hpp"

namespace rigfw {

//! What a board's handler made of a request.
struct LinkAnswer {
  Fault fault = Fault::none;           //!< none: done (ACK or the data reply); else the NACK's fault
  uint8_t detail = 0;                  //!< the NACK's detail (the fault table says what it holds)
  MessageId reply_id = MessageId::ack; //!< a data reply instead of the ACK (pong, param_value, ...)
  uint8_t reply_len = 0;               //!< its payload bytes, written by the handler
};

//! A refusal: the NACK's fault and detail.
constexpr LinkAnswer link_refusal(Fault f, uint8_t detail) {
  LinkAnswer a;
  a.fault = f;
  a.detail = detail;
  return a;
}

//! A data reply of `len` payload bytes (written to the handler's `reply`).
constexpr LinkAnswer link_data(MessageId id, uint8_t len) {
  LinkAnswer a;
  a.reply_id = id;
  a.reply_len = len;
  return a;
}

//! The board's side: executes what the endpoint admits.
class LinkHandler {
 public:
  //! Request `id` with its payload (`len` within the table's bounds). A data reply goes into
  //! `reply` (room for max_payload_bytes). `repeat`: the peer's retry of a request executed
  //! before, to be answered as then without acting again (a query may simply be answered anew).
  virtual LinkAnswer handle(MessageId id, const uint8_t* payload, uint8_t len, bool repeat, uint8_t* reply) = 0;

 protected:
  ~LinkHandler() = default;
};

//! What receive() did, for the board's counters and watchdogs.
enum class LinkEvent : uint8_t {
  ignored = 0,  //!< not for this address
  greeted = 1,  //!< a HELLO of this schema: the session (re)opened
  executed = 2, //!< a new request, handed to the handler
  repeated = 3, //!< a retry of an executed request, answered again
  refused = 4,  //!< answered with NACK, not executed
};

struct LinkReceipt {
  LinkEvent event = LinkEvent::ignored;
  size_t reply_bytes = 0; //!< wire bytes written to `out` (0: send nothing)
};

//! The peers an answering end keeps a session with at once.
inline constexpr size_t max_link_peers = 2;

class LinkEndpoint {
 public:
  //! The end at address `self`, starting with `session` (fresh at each start: never 0, and not
  //! the session of the start before, which the board keeps or draws at random).
  LinkEndpoint(uint8_t self, uint16_t session) : self_(self), session_(session == 0 ? 1 : session) {}

  //! The board's own HELLO to `peer`, sent at start so a peer with a session learns of the restart.
  size_t hello(uint8_t peer, uint8_t* out) {
    Hello h;
    h.session = session_;
    const Peer* known = find(peer);
    h.peer_session = known != nullptr && known->window.is_open() ? known->window.session() : 0;
    h.next_seq = seq_;
    uint8_t p[hello_bytes];
    put_hello(h, p);
    return send(peer, MessageId::hello, p, hello_bytes, seq_++, out);
  }

  //! A good frame from the decoder; writes the answer, if any, as wire bytes to `out` (room for
  //! max_wire_bytes).
  LinkReceipt receive(const FrameHeader& h, const uint8_t* payload, LinkHandler& handler, uint8_t* out) {
    LinkReceipt r;
    if (!addressed_to(h.dst, self_)) return r;
    const bool broadcast = h.dst != self_;
    const auto id = static_cast<MessageId>(h.msg_id);

    // the schema's own check first: nothing unknown or of the wrong size goes further
    const Fault form = check_message(h.msg_id, h.len);
    if (form != Fault::none) return refuse(h, form, 0, broadcast, out);

    if (id == MessageId::hello) {
      Hello theirs;
      get_hello(payload, h.len, theirs);
      if (!same_schema(theirs)) return refuse(h, Fault::wrong_schema, 0, broadcast, out);
      Peer& p = place_for(h.src);
      p.window.open(h.session, theirs.next_seq);
      p.greeted = ++greetings_;
      peer_ = h.src;
      r.event = LinkEvent::greeted;
      if (!broadcast) r.reply_bytes = hello(h.src, out);
      return r;
    }

    // the stop first, whatever its session and seq (and as new, even when a repeat): stopping is
    // always safe and never harmful twice; it is then answered as its admission says
    uint8_t reply[max_payload_bytes];
    const bool stop = id == MessageId::emergency_stop;
    LinkAnswer stopped;
    if (stop) stopped = handler.handle(id, payload, h.len, false, reply);
    // a broadcast stop is answered by nobody, so it goes no further: its seq, whatever it is, must
    // not move a peer's window (a stop with an old seq would otherwise refuse that peer's next
    // requests as stale until its seqs wrapped round)
    if (stop && broadcast) {
      r.event = LinkEvent::executed;
      return r;
    }

    Fault why = Fault::none;
    Peer* sender = find(h.src);
    Admission a = sender != nullptr ? sender->window.admit(h.session, h.seq, why) : refused(why, Fault::no_session);
    if (a == Admission::refuse) return refuse(h, why, 0, broadcast, out);
    SeqWindow& window = sender->window;

    // a repeat of a refused request (or of one from before the HELLO) is refused again with the
    // fault it had (the window keeps no detail: 0), without the handler
    if (a == Admission::repeat && window.reply(h.seq) != Fault::none) {
      r.event = LinkEvent::repeated;
      if (!broadcast) r.reply_bytes = reply_to(h, MessageId::nack, window.reply(h.seq), 0, out);
      return r;
    }
    const LinkAnswer answer = stop ? stopped : handler.handle(id, payload, h.len, a == Admission::repeat, reply);
    if (a == Admission::execute) window.record(h.seq, answer.fault);
    r.event = a == Admission::execute ? LinkEvent::executed : LinkEvent::repeated;
    if (broadcast) return r;
    if (answer.fault != Fault::none) {
      r.reply_bytes = reply_to(h, MessageId::nack, answer.fault, answer.detail, out);
    } else if (answer.reply_id != MessageId::ack) {
      r.reply_bytes = send(h.src, answer.reply_id, reply, answer.reply_len, h.seq, out);
    } else if ((h.flags & flag_ack_wanted) != 0) {
      r.reply_bytes = reply_to(h, MessageId::ack, Fault::none, 0, out);
    }
    return r;
  }

  [[nodiscard]] uint16_t session() const { return session_; }
  [[nodiscard]] uint8_t address() const { return self_; }
  //! True when some peer has greeted this end since it started.
  [[nodiscard]] bool has_session() const {
    for (const Peer& p : peers_)
      if (p.window.is_open()) return true;
    return false;
  }
  //! True when `address` has greeted this end and is still one of its peers.
  [[nodiscard]] bool has_session_with(uint8_t address) const { return find(address) != nullptr; }
  //! The peer that greeted last.
  [[nodiscard]] uint8_t peer() const { return peer_; }

 private:
  struct Peer {
    uint8_t address = 0;
    uint32_t greeted = 0; //!< the count of greetings when it last greeted (0: never)
    SeqWindow window;
  };

  [[nodiscard]] const Peer* find(uint8_t address) const {
    for (const Peer& p : peers_)
      if (p.greeted != 0 && p.address == address) return &p;
    return nullptr;
  }
  Peer* find(uint8_t address) {
    for (Peer& p : peers_)
      if (p.greeted != 0 && p.address == address) return &p;
    return nullptr;
  }
  // the peer's own place, else a free one, else the place of the one that greeted longest ago
  Peer& place_for(uint8_t address) {
    if (Peer* known = find(address)) return *known;
    Peer* oldest = &peers_[0];
    for (Peer& p : peers_) {
      if (p.greeted == 0) {
        oldest = &p;
        break;
      }
      if (p.greeted < oldest->greeted) oldest = &p;
    }
    *oldest = Peer{};
    oldest->address = address;
    return *oldest;
  }

  static Admission refused(Fault& fault, Fault why) {
    fault = why;
    return Admission::refuse;
  }

  LinkReceipt refuse(const FrameHeader& h, Fault fault, uint8_t detail, bool broadcast, uint8_t* out) {
    LinkReceipt r;
    r.event = LinkEvent::refused;
    if (!broadcast) r.reply_bytes = reply_to(h, MessageId::nack, fault, detail, out);
    return r;
  }

  // ACK or NACK naming the frame answered
  size_t reply_to(const FrameHeader& h, MessageId kind, Fault fault, uint8_t detail, uint8_t* out) {
    Reply rep;
    rep.session = h.session;
    rep.seq = h.seq;
    rep.msg_id = h.msg_id;
    rep.fault = fault;
    rep.detail = detail;
    uint8_t p[reply_bytes];
    put_reply(rep, p);
    return send(h.src, kind, p, reply_bytes, h.seq, out);
  }

  // a frame of this end's session; an answer carries the seq of the request it answers, so the
  // asking end matches a data reply as it matches an ACK
  size_t send(uint8_t dst, MessageId id, const uint8_t* payload, uint8_t len, uint16_t seq, uint8_t* out) {
    const FrameHeader f{wire_version, 0, session_, seq, dst, self_, static_cast<uint8_t>(id), len};
    return encode_frame(f, payload, out);
  }

  uint8_t self_;
  uint16_t session_;
  uint16_t seq_ = 0;
  uint8_t peer_ = 0;
  uint32_t greetings_ = 0;
  Peer peers_[max_link_peers];
};

} // namespace rigfw
