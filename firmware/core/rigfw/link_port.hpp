#pragma once
// A board's answering end on a serial line: the bytes the line received, decoded into frames
// (rigfw/frame_decoder.hpp), each good one handed to the endpoint (rigfw/link_endpoint.hpp), its
// answer written back. What the board's main loop calls, between its control periods, for its
// leg bus (a joint or hip board) or its host link (the main board). Counters for the board's
// telemetry: frames taken, frames the decoder refused, answer bytes the line did not take (the
// line's transmit buffer was full: the peer's retry asks again).
#include <stddef.h>
#include <stdint.h>

#include "rigfw/frame_decoder.hpp"
#include "rigfw/link_endpoint.hpp"
#include "righal/serial.hpp"

namespace rigfw {

struct LinkPortCounts {
  uint32_t frames = 0;     //!< good frames decoded, for this address or not
  uint32_t bad_frames = 0; //!< frames the decoder refused (CRC, stuffing, length, version)
  uint32_t executed = 0;   //!< new requests handed to the handler
  uint32_t refused = 0;    //!< requests answered with NACK
  uint32_t tx_dropped = 0; //!< answer bytes the line did not take
};

class LinkPort {
 public:
  //! The end at address `self`, with this start's `session` (rigfw/link_endpoint.hpp).
  LinkPort(uint8_t self, uint16_t session) : endpoint_(self, session) {}

  //! The board's HELLO to `peer`, sent once at start, on a line of its own (the main board's USB
  //! link to the host). Never on a half-duplex bus: there only the master speaks first, and a
  //! restarted board's NACK no_session tells the master to greet it again.
  void start(righal::Serial& line, uint8_t peer) {
    uint8_t wire[max_wire_bytes];
    send(line, wire, endpoint_.hello(peer, wire));
  }

  //! Takes every byte waiting on `line`, answers each good frame through `handler`. Returns the
  //! frames that reached the handler (new or repeated), which a board's watchdog counts as the
  //! peer being alive.
  uint32_t poll(righal::Serial& line, LinkHandler& handler) {
    uint32_t handled = 0;
    for (int c = line.read(); c >= 0; c = line.read()) {
      const FrameStatus s = decoder_.push(static_cast<uint8_t>(c));
      if (s == FrameDecoder::pending) continue;
      if (s != FrameStatus::ok) {
        ++counts_.bad_frames;
        continue;
      }
      ++counts_.frames;
      uint8_t wire[max_wire_bytes];
      const LinkReceipt r = endpoint_.receive(decoder_.header(), decoder_.payload(), handler, wire);
      if (r.event == LinkEvent::executed) ++counts_.executed;
      if (r.event == LinkEvent::refused) ++counts_.refused;
      if (r.event == LinkEvent::executed || r.event == LinkEvent::repeated) ++handled;
      send(line, wire, r.reply_bytes);
    }
    return handled;
  }

  [[nodiscard]] const LinkEndpoint& endpoint() const { return endpoint_; }
  [[nodiscard]] const LinkPortCounts& counts() const { return counts_; }

 private:
  void send(righal::Serial& line, const uint8_t* wire, size_t n) {
    if (n == 0) return;
    const size_t took = line.write(reinterpret_cast<const char*>(wire), n);
    counts_.tx_dropped += static_cast<uint32_t>(n - took);
  }

  LinkEndpoint endpoint_;
  FrameDecoder decoder_;
  LinkPortCounts counts_;
};

} // namespace rigfw
