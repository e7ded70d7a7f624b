#pragma once
// Several boards asked at once over one port (the main board routes what is for a leg board), for
// work that keeps the legs busy in parallel (ota-push): each board has its own end of the link
// (rigfw/link_requester.hpp), one request waiting at a time, its own timer and retries, and what
// arrives goes to the end it answers. A request starts with start() and ends in poll(): answered,
// refused, or lost (every attempt unanswered, or the board restarted after an unanswered attempt:
// it may have run once). A board found restarted before it saw the request is greeted anew and
// asked once more, as LinkClient does. Not thread-safe.
#include <chrono>
#include <cstdint>
#include <map>
#include <span>
#include <vector>

#include "rig/bus/link_client.hpp"
#include "rig/bus/transport.hpp"
#include "rigfw/link_requester.hpp"

namespace rig::bus {

//! How a request to one of the group's boards ended.
struct LinkOutcome {
  enum class Kind { answered, refused, lost };
  std::uint8_t peer = 0;
  Kind kind = Kind::lost;
  LinkReply reply;                       //!< answered: the ACK or the data reply
  rigfw::Fault fault = rigfw::Fault::none; //!< refused: why
  std::uint8_t detail = 0;
};

class LinkGroup {
 public:
  //! `options` for every board: each attempt's timeout and the attempts per request (and HELLO).
  LinkGroup(Transport& link, LinkOptions options);

  //! A request to `peer`, greeting it first when need be; at most one per peer waits.
  void start(std::uint8_t peer, rigfw::MessageId id, std::span<const std::uint8_t> payload);
  //! True while `peer`'s request waits.
  [[nodiscard]] bool waiting(std::uint8_t peer) const;
  //! True while any request waits.
  [[nodiscard]] bool busy() const;
  //! Reads what arrives until a request ends or `max_wait` has passed (retrying what times out
  //! meanwhile); the requests that ended.
  std::vector<LinkOutcome> poll(Millis max_wait);

 private:
  using Clock = std::chrono::steady_clock;
  struct Peer {
    explicit Peer(const rigfw::LinkRequester& e) : end(e) {}
    rigfw::LinkRequester end;
    bool waiting = false;
    bool greeting = false;   // a HELLO out, the request sent once greeted
    bool sent_again = false; // resent after a restart it never saw
    int attempts = 0;        // of the HELLO or the request
    Clock::time_point deadline;
    rigfw::MessageId id = rigfw::MessageId::ping;
    std::vector<std::uint8_t> payload;
  };
  void send_request(Peer& p);
  void send_hello(Peer& p);
  void write(const std::uint8_t* wire, std::size_t n);
  // a frame for `p` that ended its request, or nothing
  bool take(Peer& p, const rigfw::FrameHeader& h, const std::uint8_t* payload, std::vector<LinkOutcome>& ended);
  void timed_out(Peer& p, std::vector<LinkOutcome>& ended);

  Transport& link_;
  LinkOptions options_;
  std::uint16_t session_;
  std::map<std::uint8_t, Peer> peers_;
  rigfw::FrameDecoder decoder_;
};

} // namespace rig::bus
