// Several boards asked at once over one port (rig/bus/link_group.hpp).
#include "rig/bus/link_group.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "rig/io/error.hpp"

namespace rig::bus {

using rigfw::LinkResult;

LinkGroup::LinkGroup(Transport& link, LinkOptions options) : link_(link), options_(options), session_(fresh_session()) {
  if (options_.attempts < 1) options_.attempts = 1;
}

void LinkGroup::write(const std::uint8_t* wire, std::size_t n) {
  link_.write(std::string_view(reinterpret_cast<const char*>(wire), n), options_.timeout);
}

void LinkGroup::send_hello(Peer& p) {
  std::uint8_t wire[rigfw::max_wire_bytes];
  write(wire, p.end.hello(wire));
  p.greeting = true;
  ++p.attempts;
  p.deadline = Clock::now() + options_.timeout;
}

void LinkGroup::send_request(Peer& p) {
  std::uint8_t wire[rigfw::max_wire_bytes];
  write(wire, p.end.request(p.id, p.payload.data(), static_cast<std::uint8_t>(p.payload.size()), true, wire));
  p.greeting = false;
  p.attempts = 1;
  p.deadline = Clock::now() + options_.timeout;
}

void LinkGroup::start(std::uint8_t peer, rigfw::MessageId id, std::span<const std::uint8_t> payload) {
  if (payload.size() > rigfw::max_payload_bytes) throw Error(Exit::data, fmt::format("a payload of {} bytes (at most 240)", payload.size()));
  auto it = peers_.try_emplace(peer, rigfw::LinkRequester(rigfw::host_address, peer, session_)).first;
  Peer& p = it->second;
  if (p.waiting) throw std::logic_error("LinkGroup::start: a request already waits for this board");
  p.waiting = true;
  p.sent_again = false;
  p.attempts = 0;
  p.id = id;
  p.payload.assign(payload.begin(), payload.end());
  if (p.end.greeted()) send_request(p);
  else send_hello(p);
}

bool LinkGroup::waiting(std::uint8_t peer) const {
  const auto it = peers_.find(peer);
  return it != peers_.end() && it->second.waiting;
}

bool LinkGroup::busy() const {
  return std::any_of(peers_.begin(), peers_.end(), [](const auto& kv) { return kv.second.waiting; });
}

bool LinkGroup::take(Peer& p, const rigfw::FrameHeader& h, const std::uint8_t* payload, std::vector<LinkOutcome>& ended) {
  const rigfw::LinkResponse r = p.end.receive(h, payload);
  if (!p.waiting) return false;
  LinkOutcome out;
  out.peer = p.end.peer();
  switch (r.result) {
    case LinkResult::greeted:
      if (p.greeting) send_request(p);
      return false;
    case LinkResult::done:
      if (p.greeting) return false;
      out.kind = LinkOutcome::Kind::answered;
      out.reply.id = r.id;
      out.reply.payload.assign(r.payload, r.payload + r.len);
      break;
    case LinkResult::refused:
      out.kind = LinkOutcome::Kind::refused;
      out.fault = r.fault;
      out.detail = r.detail;
      break;
    case LinkResult::not_executed:
      // restarted before it saw the request: greeted anew, then asked once more
      if (!p.sent_again) {
        p.sent_again = true;
        p.attempts = 0;
        send_hello(p);
        return false;
      }
      out.kind = LinkOutcome::Kind::lost;
      break;
    case LinkResult::uncertain: out.kind = LinkOutcome::Kind::lost; break;
    case LinkResult::restarted:
      // a fresh start announced while greeting: the next HELLO is answered
      return false;
    case LinkResult::none: return false;
  }
  p.waiting = false;
  ended.push_back(std::move(out));
  return true;
}

void LinkGroup::timed_out(Peer& p, std::vector<LinkOutcome>& ended) {
  if (p.attempts < options_.attempts) {
    if (p.greeting) {
      send_hello(p);
    } else {
      std::uint8_t wire[rigfw::max_wire_bytes];
      write(wire, p.end.retry(wire));
      ++p.attempts;
      p.deadline = Clock::now() + options_.timeout;
    }
    return;
  }
  if (!p.greeting) p.end.give_up();
  p.waiting = false;
  LinkOutcome out;
  out.peer = p.end.peer();
  out.kind = LinkOutcome::Kind::lost;
  ended.push_back(std::move(out));
}

std::vector<LinkOutcome> LinkGroup::poll(Millis max_wait) {
  std::vector<LinkOutcome> ended;
  const auto give_up = Clock::now() + max_wait;
  char buffer[512];
  while (ended.empty()) {
    // read until the first deadline of a waiting request, or the poll's end
    auto until = give_up;
    for (const auto& [peer, p] : peers_)
      if (p.waiting) until = std::min(until, p.deadline);
    const auto now = Clock::now();
    const std::size_t n = now < until ? link_.read_some(buffer, std::chrono::duration_cast<Millis>(until - now) + Millis(1)) : 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (decoder_.push(static_cast<std::uint8_t>(buffer[k])) != rigfw::FrameStatus::ok) continue;
      const auto it = peers_.find(decoder_.header().src);
      if (it != peers_.end()) take(it->second, decoder_.header(), decoder_.payload(), ended);
    }
    const auto after = Clock::now();
    for (auto& [peer, p] : peers_)
      if (p.waiting && after >= p.deadline) timed_out(p, ended);
    if (after >= give_up) break;
  }
  return ended;
}

} // namespace rig::bus
