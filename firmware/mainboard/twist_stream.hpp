#pragma once
// The main board's timed body twists (message twist_stream): rows of a twist table, each at its
// time on the stream's clock, queued as the host sends them ahead and driven at the app's ticks
// on the board's own clock, so the host's timing jitter never reaches the wheels. The stream's
// clock starts at the app's next tick after the first row (flag first); at each tick the twist is
// linear in time between the rows either side, as sim-run wheel-leg drives a twist table in-process
// (rig/sim/wheel_leg_run.hpp); after the last row (flag last) the robot stops. A row that comes
// after its time is taken and counted late; one whose time is not after the queue's last is refused.
// Units: microseconds on the board's clock (wrap-safe differences).
#include <stddef.h>
#include <stdint.h>

#include "rigfw/wheel_leg_kinematics.hpp"

namespace mainboard {

inline constexpr uint8_t twist_stream_first = 1; //!< the row starts a new stream
inline constexpr uint8_t twist_stream_last = 2;  //!< the robot stops after this row

template <class S>
class TwistStream {
 public:
  static constexpr uint8_t capacity = 32;

  enum class Take : uint8_t { taken, full, out_of_order, not_started };

  //! A row at stream time `t_us`; `next_tick_us`: when the app ticks next (a first row's origin).
  Take push(uint32_t now_us, uint32_t next_tick_us, uint32_t t_us, const rigfw::BodyTwist<S>& twist, uint8_t flags) {
    if ((flags & twist_stream_first) != 0) {
      count_ = 0;
      head_ = 0;
      late_ = 0;
      ended_ = false;
      active_ = true;
      origin_us_ = next_tick_us;
    } else if (!active_ || ended_) {
      return Take::not_started;
    }
    if (count_ == capacity) return Take::full;
    if (count_ > 0 && !(t_us > row(count_ - 1).t_us)) return Take::out_of_order;
    if (stream_time_us(now_us) > static_cast<int32_t>(t_us)) ++late_;
    rows_[(head_ + count_) % capacity] = {t_us, twist};
    ++count_;
    if ((flags & twist_stream_last) != 0) ended_ = true;
    return Take::taken;
  }

  //! Ends the stream (a stop, the host watchdog, a new command).
  void cancel() { active_ = false; }

  //! At the app's tick at `now_us`: the twist to drive, in `twist`; false when the robot is to stop
  //! (the stream ended). Only while active().
  bool at_tick(uint32_t now_us, rigfw::BodyTwist<S>& twist) {
    const int32_t s = stream_time_us(now_us);
    // the rows before the one at or before s are spent
    while (count_ >= 2 && static_cast<int32_t>(row(1).t_us) <= s) pop();
    if (count_ == 0) return keep(twist);
    const Row& a = row(0);
    if (count_ == 1 || s <= static_cast<int32_t>(a.t_us)) {
      if (ended_ && count_ == 1 && s > static_cast<int32_t>(a.t_us)) {
        active_ = false;
        return false;
      }
      last_ = twist = a.twist;
      return true;
    }
    // between a and b (eq. of a line through both rows)
    const Row& b = row(1);
    const S w = S(s - static_cast<int32_t>(a.t_us)) / S(b.t_us - a.t_us);
    twist = {a.twist.v + w * (b.twist.v - a.twist.v), a.twist.vn + w * (b.twist.vn - a.twist.vn),
             a.twist.omega + w * (b.twist.omega - a.twist.omega)};
    last_ = twist;
    return true;
  }

  //! The stream's clock at `now_us` (negative before its origin).
  [[nodiscard]] int32_t stream_time_us(uint32_t now_us) const { return static_cast<int32_t>(now_us - origin_us_); }
  [[nodiscard]] bool active() const { return active_; }
  [[nodiscard]] uint8_t free() const { return static_cast<uint8_t>(capacity - count_); }
  [[nodiscard]] uint16_t late() const { return late_; }
  //! The tick at `tick_us` would need a row the host has not sent yet (the stream is not over and
  //! no row is at or after that time): an emulator without pacing waits for the host then.
  [[nodiscard]] bool starved(uint32_t tick_us) const {
    return active_ && !ended_ && (count_ == 0 || static_cast<int32_t>(row(count_ - 1).t_us) < stream_time_us(tick_us));
  }

 private:
  struct Row {
    uint32_t t_us = 0;
    rigfw::BodyTwist<S> twist;
  };
  [[nodiscard]] const Row& row(uint8_t k) const { return rows_[(head_ + k) % capacity]; }
  void pop() {
    head_ = static_cast<uint8_t>((head_ + 1) % capacity);
    --count_;
  }
  // no row yet or any more: the last twist driven (the host is late), or stop when the stream ended
  bool keep(rigfw::BodyTwist<S>& twist) {
    if (ended_) {
      active_ = false;
      return false;
    }
    twist = last_;
    return true;
  }

  Row rows_[capacity];
  uint8_t head_ = 0, count_ = 0;
  uint16_t late_ = 0;
  bool active_ = false, ended_ = false;
  uint32_t origin_us_ = 0;
  rigfw::BodyTwist<S> last_{};
};

} // namespace mainboard
