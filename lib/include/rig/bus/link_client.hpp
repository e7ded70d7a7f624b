#pragma once
// The host's end of a binary link (rigfw/link_requester.hpp, the code the main board runs on its
// leg buses) over a Transport: HELLO until the board answers, then requests, each retried at its
// timeout with the same session and seq, a bounded number of times. A board that stays silent,
// refuses, or restarts while a request waits is an error (exit 1) that says which; a request the
// restarted board never saw is sent again once, after greeting it anew. Not thread-safe.
#include <chrono>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "rig/bus/frame_codec.hpp"
#include "rig/bus/transport.hpp"
#include "rigfw/bus_address.hpp"
#include "rigfw/link_requester.hpp"

namespace rig::bus {

struct LinkOptions {
  Millis timeout{50}; //!< for the answer to each attempt
  int attempts = 5;   //!< per request or HELLO, the first one included (>= 1)
};

//! An answer: the ACK (id ack, no payload) or the data reply.
struct LinkReply {
  rigfw::MessageId id = rigfw::MessageId::ack;
  std::vector<std::uint8_t> payload;
};

//! What the link did, for --stats and reports.
struct LinkCounters {
  std::uint64_t requests = 0;
  std::uint64_t attempts = 0;   //!< frames sent for requests and HELLOs, retries included
  std::uint64_t greetings = 0;  //!< HELLOs answered
  std::uint64_t restarts = 0;   //!< the board found restarted
  std::uint64_t ignored = 0;    //!< good frames that answered nothing waiting (late, repeated)
  std::vector<double> round_trip_us; //!< per answered request: from its last attempt's send to the answer
};

class LinkClient {
 public:
  //! The host (rigfw::host_address) asking `peer` over `link`, with a fresh `session` (never 0).
  LinkClient(Transport& link, std::uint8_t peer, LinkOptions options, std::uint16_t session);

  //! Greets the board (again); an error (1) when it does not answer in options' attempts.
  void greet();
  //! A request that wants its answer (greeting first if need be). `what` names it in errors
  //! ("param_set leg0.joint1"). Errors (1): no answer; a NACK (its fault named); a restart of the
  //! board after an unanswered attempt (executed at most once, not sent again).
  LinkReply call(rigfw::MessageId id, std::span<const std::uint8_t> payload, const std::string& what);
  //! The same, but a NACK is returned (its fault in `refusal`, the reply's id nack) instead of
  //! thrown, for a caller that acts on it (a full queue: send again later).
  LinkReply call(rigfw::MessageId id, std::span<const std::uint8_t> payload, const std::string& what, rigfw::Fault& refusal);
  //! A request to the peer sent once, not answered (a streamed reference).
  void send(rigfw::MessageId id, std::span<const std::uint8_t> payload);
  //! Good frames that answer no request (a board's telemetry) go to `handler` from now on.
  void on_unasked(std::function<void(const rigfw::FrameHeader&, const std::uint8_t*)> handler) { unasked_ = std::move(handler); }
  //! Reads what arrives for `duration`, the frames to on_unasked's handler.
  void listen(Millis duration);

  [[nodiscard]] const LinkCounters& counters() const { return counters_; }
  [[nodiscard]] const rigfw::LinkRequester& requester() const { return end_; }

 private:
  // the responses to what arrives within the timeout, until one concerns the waiting request
  rigfw::LinkResult await(LinkReply* reply, rigfw::Fault* fault, std::uint8_t* detail);
  void write_frame(const std::uint8_t* wire, std::size_t n);
  // bytes left from the last read, else what arrives before `deadline` (0: none came)
  std::size_t next_bytes(std::span<char> buffer, std::chrono::steady_clock::time_point deadline);

  Transport& link_;
  LinkOptions options_;
  rigfw::LinkRequester end_;
  rigfw::FrameDecoder decoder_;
  std::vector<char> pending_; // bytes read but not yet decoded (after a frame that ended a wait)
  LinkCounters counters_;
  std::function<void(const rigfw::FrameHeader&, const std::uint8_t*)> unasked_;
};

//! A session for a new host run: never 0, and unlikely to be the previous run's (from the clock).
std::uint16_t fresh_session();

} // namespace rig::bus
