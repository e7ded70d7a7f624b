#pragma once
// The asking end of a link (doc/design.md, Sessions and retries): the host on the main board's
// link, the main board on each leg bus (it is the buses' only master). The other end is a
// rigfw/link_endpoint.hpp. One request waits for its answer at a time, retried with the same
// (session, seq) when the caller's timer says so; the answer is matched by the peer's session
// (from its HELLO) and the request's seq, so a late answer to something earlier is never taken
// for this one. When the peer turns out to have restarted (its own HELLO, or a NACK no_session or
// stale_session), the waiting request is:
//   not_executed  if the new peer's NACK answered its only attempt: send it again once greeted;
//   uncertain     if an attempt went unanswered (the peer's HELLO came instead, or a retry was
//                 needed): the old peer may have executed it, the new one never will. It is
//                 reported, never resent (executed at most once).
// Two cases it cannot tell. A frame the link duplicated, one copy executed by the old peer and the
// other refused by the new one, is reported not_executed (a restart takes far longer than a
// frame, so only an injected fault does that). A peer's start HELLO still unread when a request
// is sent makes that request uncertain though the peer never saw it (safe: nothing runs twice).
// No heap: the waiting request's header and payload are kept for its retries.
#include <stddef.h>
#include <stdint.h>

#include "rigfw/frame.hpp"
#include "rigfw/link_messages.hpp"
#include "rigfw/message_ids.hpp"

namespace rigfw {

//! What a frame from the peer meant.
enum class LinkResult : uint8_t {
  none = 0,         //!< nothing for this end (another peer, a stale answer, an unrequested frame)
  greeted = 1,      //!< the peer answered our HELLO: requests may go
  done = 2,         //!< the waiting request's ACK or data reply (payload in the response)
  refused = 3,      //!< its NACK (or our HELLO's: wrong_schema): not executed; `fault` says why
  not_executed = 4, //!< the peer restarted before it saw the request: greet again, then resend
  uncertain = 5,    //!< the peer restarted after an unanswered attempt: executed at most once
  restarted = 6,    //!< the peer restarted with no request waiting: greet again
};

struct LinkResponse {
  LinkResult result = LinkResult::none;
  MessageId id = MessageId::ack; //!< done: ack or the data reply's id
  const uint8_t* payload = nullptr; //!< done: the data reply's payload (valid until the next frame)
  uint8_t len = 0;
  Fault fault = Fault::none;     //!< refused: the NACK's fault
  uint8_t detail = 0;
};

class LinkRequester {
 public:
  //! The end at `self` asking `peer`, starting with `session` (fresh at each start, never 0) and
  //! `first_seq` (any: the peer's window follows our HELLO).
  LinkRequester(uint8_t self, uint8_t peer, uint16_t session, uint16_t first_seq = 0)
      : self_(self), peer_(peer), session_(session == 0 ? 1 : session), seq_(first_seq) {}

  //! HELLO to the peer (again on a timeout, until greeted()).
  size_t hello(uint8_t* out) {
    Hello h;
    h.session = session_;
    h.peer_session = peer_session_;
    h.next_seq = seq_;
    uint8_t p[hello_bytes];
    put_hello(h, p);
    FrameHeader f = header(MessageId::hello, hello_bytes, 0);
    f.seq = seq_;
    return encode_frame(f, p, out);
  }

  //! A new request; waiting() until its answer when it wants one (every query does; an action
  //! with `ack_wanted`). Without, it is sent once and forgotten (a streamed reference).
  size_t request(MessageId id, const uint8_t* payload, uint8_t len, bool ack_wanted, uint8_t* out) {
    FrameHeader f = header(id, len, ack_wanted ? flag_ack_wanted : 0);
    f.seq = seq_++;
    // a request without an answer leaves the one waiting, if any, waiting
    if (ack_wanted) {
      waiting_ = true;
      waiting_frame_ = f;
      for (size_t k = 0; k < len && k < max_payload_bytes; ++k) waiting_payload_[k] = payload[k];
      attempts_ = 1;
    }
    return encode_frame(f, payload, out);
  }

  //! The waiting request again, the same session and seq, marked as a retry.
  size_t retry(uint8_t* out) {
    if (!waiting_) return 0;
    ++attempts_;
    FrameHeader f = waiting_frame_;
    f.flags = static_cast<uint8_t>(f.flags | flag_retry);
    return encode_frame(f, waiting_payload_, out);
  }

  //! The caller's retries are spent: the waiting request is dropped, executed at most once.
  void give_up() { waiting_ = false; }

  //! A good frame from the decoder.
  LinkResponse receive(const FrameHeader& h, const uint8_t* payload) {
    LinkResponse r;
    if (h.src != peer_ || h.dst != self_ || (h.flags & flag_unasked) != 0) return r;
    const auto id = static_cast<MessageId>(h.msg_id);
    if (id == MessageId::hello) {
      Hello theirs;
      if (!get_hello(payload, h.len, theirs) || !same_schema(theirs)) return r;
      if (theirs.peer_session == session_) {
        // the answer to our HELLO
        peer_session_ = h.session;
        greeted_ = true;
        r.result = LinkResult::greeted;
        return r;
      }
      if (peer_session_ != 0 && h.session == peer_session_) return r; // an old answer, repeated
      // the peer announcing a fresh start: a request waiting has gone unanswered
      return peer_restarted(r, true);
    }
    if (id == MessageId::nack && !greeted_) {
      // a HELLO refused: the board's schema is another (wrong_schema)
      Reply rep;
      if (!get_reply(payload, h.len, rep) || rep.session != session_ || rep.msg_id != static_cast<uint8_t>(MessageId::hello)) return r;
      r.result = LinkResult::refused;
      r.fault = rep.fault;
      r.detail = rep.detail;
      return r;
    }
    if (!waiting_ || (h.session != peer_session_ && id != MessageId::nack)) return r;
    if (id == MessageId::ack || id == MessageId::nack) {
      Reply rep;
      if (!get_reply(payload, h.len, rep) || rep.session != session_ || rep.seq != waiting_frame_.seq) return r;
      if (id == MessageId::ack) return finished(r, LinkResult::done);
      if (rep.fault == Fault::no_session || rep.fault == Fault::stale_session) return peer_restarted(r, attempts_ > 1);
      r.fault = rep.fault;
      r.detail = rep.detail;
      return finished(r, LinkResult::refused);
    }
    if (h.seq != waiting_frame_.seq) return r;
    r.id = id;
    r.payload = payload;
    r.len = h.len;
    return finished(r, LinkResult::done);
  }

  [[nodiscard]] bool greeted() const { return greeted_; }
  [[nodiscard]] bool waiting() const { return waiting_; }
  [[nodiscard]] MessageId waiting_for() const { return static_cast<MessageId>(waiting_frame_.msg_id); }
  [[nodiscard]] uint32_t attempts() const { return attempts_; }
  [[nodiscard]] uint16_t session() const { return session_; }
  [[nodiscard]] uint16_t peer_session() const { return peer_session_; }
  [[nodiscard]] uint8_t peer() const { return peer_; }

 private:
  FrameHeader header(MessageId id, uint8_t len, uint8_t flags) const {
    return FrameHeader{wire_version, flags, session_, 0, peer_, self_, static_cast<uint8_t>(id), len};
  }

  LinkResponse finished(LinkResponse r, LinkResult result) {
    waiting_ = false;
    r.result = result;
    return r;
  }

  // the peer has no session of ours: greet again; the waiting request is uncertain when an
  // attempt of it went unanswered, else (the new peer refused the only one) not executed
  LinkResponse peer_restarted(LinkResponse r, bool unanswered_attempt) {
    greeted_ = false;
    if (!waiting_) {
      r.result = LinkResult::restarted;
      return r;
    }
    return finished(r, unanswered_attempt ? LinkResult::uncertain : LinkResult::not_executed);
  }

  uint8_t self_;
  uint8_t peer_;
  uint16_t session_;
  uint16_t seq_;
  uint16_t peer_session_ = 0;
  bool greeted_ = false;
  bool waiting_ = false;
  FrameHeader waiting_frame_;
  uint8_t waiting_payload_[max_payload_bytes] = {};
  uint32_t attempts_ = 0;
};

} // namespace rigfw
