#pragma once
// The receiving end of a byte stream of frames (rigfw/frame.hpp): a byte in at a time, a frame
// out at each 0x00. It unstuffs as the bytes come, so it holds one frame (254 bytes) and nothing
// else. Every 0x00 starts afresh, whatever came before it: a dropped, inserted or altered byte
// spoils only the frame it falls in, and a lost 0x00 only the two frames it joined.
#include <stddef.h>
#include <stdint.h>

#include "rigfw/cobs.hpp"
#include "rigfw/frame.hpp"

namespace rigfw {

//! What the decoder has seen; warnings as data, not failures.
struct FrameCounters {
  uint32_t frames = 0;       //!< good frames handed out
  uint32_t bad_stuffing = 0;
  uint32_t bad_size = 0;     //!< too short, too long or a wrong len
  uint32_t bad_crc = 0;
  uint32_t bad_header = 0;   //!< intact but of another version or with unknown flags
};

class FrameDecoder {
 public:
  //! Feeds one wire byte. Returns FrameStatus::ok when a good frame is complete (header() and
  //! payload() hold it until the next push), the reason at a 0x00 that ended a bad one, and
  //! `pending` otherwise (a byte inside a frame, or a 0x00 after nothing).
  static constexpr FrameStatus pending = static_cast<FrameStatus>(0xFF);

  FrameStatus push(uint8_t byte) {
    FrameStatus s = pending;
    push(&byte, 1, s);
    return s;
  }

  //! Feeds bytes up to and including the first 0x00 among the `n` at `in`; returns how many it
  //! took and sets `status` as push(byte) does for the last of them. The same decoder as above,
  //! a buffer at a time (its state kept in registers, not reread after each byte stored).
  size_t push(const uint8_t* in, size_t n, FrameStatus& status) {
    status = pending;
    Unstuffing u = u_;
    size_t i = 0;
    while (i < n) {
      const uint8_t b = in[i++];
      if (b == frame_delimiter) {
        u_ = u;
        status = finish();
        return i;
      }
      if (u.overrun) continue;
      if (u.left != 0) {
        // the current group's data bytes, as many as have come, in one run
        --u.left;
        if (u.size == max_frame_bytes) {
          u.overrun = true;
          continue;
        }
        raw_[u.size++] = b;
        size_t room = max_frame_bytes - u.size;
        size_t run = n - i < u.left ? n - i : u.left;
        if (run > room) run = room;
        const size_t k = detail::copy_nonzero(in + i, run, raw_ + u.size); // up to a delimiter
        u.size += k;
        u.left = static_cast<uint8_t>(u.left - k);
        i += k;
        continue;
      }
      // a code byte: the group before it (not full) stood for a 0x00
      if (u.started && u.code != 0xFF) {
        if (u.size == max_frame_bytes) {
          u.overrun = true;
          continue;
        }
        raw_[u.size++] = 0;
      }
      u.after_full = u.started && u.code == 0xFF;
      u.started = true;
      u.code = b;
      u.left = static_cast<uint8_t>(b - 1);
    }
    u_ = u;
    return i;
  }

  [[nodiscard]] const FrameHeader& header() const { return header_; }
  [[nodiscard]] const uint8_t* payload() const { return raw_ + frame_header_bytes; }
  [[nodiscard]] const FrameCounters& counters() const { return counters_; }

 private:
  // a 0x00: judge what came since the last one, then start afresh
  FrameStatus finish() {
    FrameStatus s = pending;
    if (u_.overrun) {
      s = FrameStatus::too_long;
    } else if (u_.started) {
      // a group cut short, or an empty last group after a full one (which no encoder writes: the
      // same bytes without it decode the same)
      const bool bad = u_.left != 0 || (u_.code == 1 && u_.after_full);
      s = bad ? FrameStatus::bad_stuffing : parse_frame(raw_, u_.size, header_);
    }
    count(s);
    u_ = Unstuffing{};
    return s;
  }

  void count(FrameStatus s) {
    switch (s) {
      case FrameStatus::ok: ++counters_.frames; break;
      case FrameStatus::bad_stuffing: ++counters_.bad_stuffing; break;
      case FrameStatus::too_short:
      case FrameStatus::too_long:
      case FrameStatus::bad_length: ++counters_.bad_size; break;
      case FrameStatus::bad_crc: ++counters_.bad_crc; break;
      case FrameStatus::bad_version:
      case FrameStatus::bad_flags: ++counters_.bad_header; break;
      default: break;
    }
  }

  // where the unstuffing of the current frame stands
  struct Unstuffing {
    size_t size = 0;         // bytes in raw_
    uint8_t code = 0;        // the current group's code byte
    uint8_t left = 0;        // data bytes still due in the current group
    bool started = false;    // a code byte came since the last 0x00
    bool after_full = false; // the current group follows a full (0xFF) one
    bool overrun = false;    // more than a frame's bytes: wait for the next 0x00
  };

  uint8_t raw_[max_frame_bytes] = {};
  Unstuffing u_;
  FrameHeader header_;
  FrameCounters counters_;
};

} // namespace rigfw
