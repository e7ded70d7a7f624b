#include "rig/bus/link_client.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include "rig/io/error.hpp"

namespace rig::bus {

using rigfw::LinkResult;

LinkClient::LinkClient(Transport& link, std::uint8_t peer, LinkOptions options, std::uint16_t session)
    : link_(link), options_(options), end_(rigfw::host_address, peer, session) {
  if (options_.attempts < 1) options_.attempts = 1;
}

void LinkClient::write_frame(const std::uint8_t* wire, std::size_t n) {
  link_.write(std::string_view(reinterpret_cast<const char*>(wire), n), options_.timeout);
  ++counters_.attempts;
}

std::size_t LinkClient::next_bytes(std::span<char> buffer, std::chrono::steady_clock::time_point deadline) {
  // what is left of the last read first, then what arrives before the deadline
  if (!pending_.empty()) {
    const std::size_t n = std::min(pending_.size(), buffer.size());
    std::copy(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n), buffer.begin());
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
    return n;
  }
  const auto now = std::chrono::steady_clock::now();
  if (now >= deadline) return 0;
  return link_.read_some(buffer, std::chrono::duration_cast<Millis>(deadline - now) + Millis(1));
}

LinkResult LinkClient::await(LinkReply* reply, rigfw::Fault* fault, std::uint8_t* detail) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + options_.timeout;
  char buffer[512];
  for (;;) {
    const std::size_t n = next_bytes(buffer, deadline);
    if (n == 0) return LinkResult::none;
    for (std::size_t k = 0; k < n; ++k) {
      if (decoder_.push(static_cast<std::uint8_t>(buffer[k])) != rigfw::FrameStatus::ok) continue;
      const rigfw::LinkResponse r = end_.receive(decoder_.header(), decoder_.payload());
      if (r.result == LinkResult::none) {
        if (unasked_) unasked_(decoder_.header(), decoder_.payload());
        else ++counters_.ignored;
        continue;
      }
      pending_.insert(pending_.begin(), buffer + k + 1, buffer + n);
      if (reply != nullptr && r.result == LinkResult::done) {
        reply->id = r.id;
        reply->payload.assign(r.payload, r.payload + r.len);
      }
      if (fault != nullptr) *fault = r.fault;
      if (detail != nullptr) *detail = r.detail;
      return r.result;
    }
  }
}

void LinkClient::greet() {
  std::uint8_t wire[rigfw::max_wire_bytes];
  for (int attempt = 0; attempt < options_.attempts; ++attempt) {
    write_frame(wire, end_.hello(wire));
    rigfw::Fault fault = rigfw::Fault::none;
    for (;;) {
      const LinkResult r = await(nullptr, &fault, nullptr);
      if (r == LinkResult::greeted) {
        ++counters_.greetings;
        return;
      }
      if (r == LinkResult::refused)
        throw Error(Exit::failed, fmt::format("the board at {} refused the HELLO: {} (its firmware's bus schema is not this rig's)",
                                              link_.name(), rigfw::fault_name(fault)));
      if (r == LinkResult::none) break; // the timeout: HELLO again
      // a board announcing its start: answered by the next HELLO
    }
  }
  throw Error(Exit::failed, fmt::format("no answer to HELLO from the board at {} ({} attempts, {} ms each)", link_.name(),
                                        options_.attempts, options_.timeout.count()));
}

LinkReply LinkClient::call(rigfw::MessageId id, std::span<const std::uint8_t> payload, const std::string& what) {
  rigfw::Fault refusal = rigfw::Fault::none;
  LinkReply r = call(id, payload, what, refusal);
  if (refusal != rigfw::Fault::none)
    throw Error(Exit::failed, fmt::format("{}: the board refused it: {} (detail {})", what, rigfw::fault_name(refusal), r.payload.empty() ? 0 : r.payload[0]));
  return r;
}

LinkReply LinkClient::call(rigfw::MessageId id, std::span<const std::uint8_t> payload, const std::string& what, rigfw::Fault& refusal) {
  refusal = rigfw::Fault::none;
  if (payload.size() > rigfw::max_payload_bytes) throw Error(Exit::data, fmt::format("{}: a payload of {} bytes (at most 240)", what, payload.size()));
  if (!end_.greeted()) greet();
  ++counters_.requests;
  std::uint8_t wire[rigfw::max_wire_bytes];
  const auto len = static_cast<std::uint8_t>(payload.size());
  std::size_t n = end_.request(id, payload.data(), len, true, wire);
  bool sent_again = false; // after a restart the board never saw it
  for (int attempt = 0; attempt < options_.attempts;) {
    if (attempt > 0) n = end_.retry(wire);
    const auto sent = std::chrono::steady_clock::now();
    write_frame(wire, n);
    ++attempt;
    LinkReply reply;
    rigfw::Fault fault = rigfw::Fault::none;
    std::uint8_t detail = 0;
    switch (await(&reply, &fault, &detail)) {
      case LinkResult::done:
        counters_.round_trip_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - sent).count());
        return reply;
      case LinkResult::refused:
        refusal = fault;
        reply.id = rigfw::MessageId::nack;
        reply.payload = {detail};
        return reply;
      case LinkResult::uncertain:
        ++counters_.restarts;
        throw Error(Exit::failed, fmt::format("{}: the board restarted before answering; the request was executed at most "
                                              "once and is not sent again",
                                              what));
      case LinkResult::not_executed:
        ++counters_.restarts;
        if (sent_again) throw Error(Exit::failed, fmt::format("{}: the board restarted twice while the request waited", what));
        greet();
        n = end_.request(id, payload.data(), len, true, wire);
        sent_again = true;
        attempt = 0;
        break;
      case LinkResult::restarted:
        ++counters_.restarts;
        break;
      default: break; // no answer in time: the next attempt
    }
  }
  end_.give_up();
  throw Error(Exit::failed, fmt::format("{}: no answer from the board at {} ({} attempts, {} ms each; it may have been executed, once)", what, link_.name(),
                                        options_.attempts, options_.timeout.count()));
}

void LinkClient::listen(Millis duration) {
  using Clock = std::chrono::steady_clock;
  const auto end = Clock::now() + duration;
  char buffer[512];
  while (Clock::now() < end) {
    const std::size_t n = next_bytes(buffer, end);
    for (std::size_t k = 0; k < n; ++k) {
      if (decoder_.push(static_cast<std::uint8_t>(buffer[k])) != rigfw::FrameStatus::ok) continue;
      const rigfw::LinkResponse r = end_.receive(decoder_.header(), decoder_.payload());
      if (r.result != LinkResult::none) ++counters_.ignored; // an answer nothing waits for
      else if (unasked_) unasked_(decoder_.header(), decoder_.payload());
    }
  }
}

void LinkClient::send(rigfw::MessageId id, std::span<const std::uint8_t> payload) {
  if (!end_.greeted()) greet();
  std::uint8_t wire[rigfw::max_wire_bytes];
  write_frame(wire, end_.request(id, payload.data(), static_cast<std::uint8_t>(payload.size()), false, wire));
}

std::uint16_t fresh_session() {
  const auto t = static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch().count());
  const auto s = static_cast<std::uint16_t>(t ^ (t >> 16) ^ (t >> 32) ^ (t >> 48));
  return s == 0 ? std::uint16_t{1} : s;
}

} // namespace rig::bus
