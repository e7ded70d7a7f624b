#pragma once
// The main board's timed streams (messages twist_stream and joint_stream): rows of a table, each
// at its time on the stream's clock, queued as the host sends them ahead and driven at the app's
// ticks on the board's own clock, so the host's timing jitter never reaches the wheels. A stream
// is of body twists (v, vn, omega) or of the legs' references (per leg steer, wheel rim speed,
// theta1, theta2), as its first row says. Its clock starts at the app's next tick after the first
// row (flag first); at each tick the values are linear in time between the rows either side, as
// sim-run wheel-leg drives a twist table in-process (rig/sim/wheel_leg_run.hpp); after the last
// row (flag last) the robot stops. A row that comes after its time is taken and counted late; one
// whose time is not after the queue's last is refused.
// Units: microseconds on the board's clock (wrap-safe differences).
#include <stddef.h>
#include <stdint.h>

namespace mainboard {

inline constexpr uint8_t stream_first = 1; //!< the row starts a new stream
inline constexpr uint8_t stream_last = 2;  //!< the robot stops after this row

//! What a stream's rows hold.
enum class StreamKind : uint8_t { twist = 0, joints = 1 };
inline constexpr uint8_t twist_values = 3;        //!< v, vn, omega
inline constexpr uint8_t joint_values_per_leg = 4; //!< steer, wheel, theta1, theta2
inline constexpr uint8_t joint_values = 16;       //!< four legs'

template <class S>
class TimedStream {
 public:
  static constexpr uint8_t capacity = 32;
  static constexpr uint8_t max_values = joint_values;
  using Values = S[max_values];

  enum class Take : uint8_t { taken, full, out_of_order, not_started, too_late };

  //! The latest row time a stream takes: its clock is an int32 of microseconds (35 min).
  static constexpr uint32_t max_t_us = 0x7FFFFFFFu;

  //! A row at stream time `t_us` of `kind` (its values_of(kind) values); `next_tick_us`: when the
  //! app ticks next (a first row's origin). A row of another kind than its stream's is out of order.
  Take push(uint32_t now_us, uint32_t next_tick_us, uint32_t t_us, StreamKind kind, const S* values, uint8_t flags) {
    if (t_us > max_t_us) return Take::too_late;
    if ((flags & stream_first) != 0) {
      count_ = 0;
      head_ = 0;
      late_ = 0;
      ended_ = false;
      active_ = true;
      kind_ = kind;
      origin_us_ = next_tick_us;
    } else if (!active_ || ended_) {
      return Take::not_started;
    }
    if (kind != kind_) return Take::out_of_order;
    if (count_ == capacity) return Take::full;
    if (count_ > 0 && !(t_us > row(count_ - 1).t_us)) return Take::out_of_order;
    if (stream_time_us(now_us) > static_cast<int32_t>(t_us)) ++late_;
    Row& r = rows_[(head_ + count_) % capacity];
    r.t_us = t_us;
    for (uint8_t k = 0; k < values_of(kind); ++k) r.v[k] = values[k];
    ++count_;
    if ((flags & stream_last) != 0) ended_ = true;
    return Take::taken;
  }

  //! Ends the stream (a stop, the host watchdog, a new command).
  void cancel() { active_ = false; }

  //! At the app's tick at `now_us`: the values to drive, in `out`; false when the robot is to stop
  //! (the stream ended). Only while active().
  bool at_tick(uint32_t now_us, Values& out) {
    const int32_t s = stream_time_us(now_us);
    const uint8_t n = values_of(kind_);
    // the rows before the one at or before s are spent
    while (count_ >= 2 && static_cast<int32_t>(row(1).t_us) <= s) pop();
    if (count_ == 0) return keep(out);
    const Row& a = row(0);
    if (count_ == 1 || s <= static_cast<int32_t>(a.t_us)) {
      if (ended_ && count_ == 1 && s > static_cast<int32_t>(a.t_us)) {
        active_ = false;
        return false;
      }
      for (uint8_t k = 0; k < n; ++k) last_[k] = out[k] = a.v[k];
      return true;
    }
    // between a and b (eq. of a line through both rows)
    const Row& b = row(1);
    const S w = S(s - static_cast<int32_t>(a.t_us)) / S(b.t_us - a.t_us);
    for (uint8_t k = 0; k < n; ++k) last_[k] = out[k] = a.v[k] + w * (b.v[k] - a.v[k]);
    return true;
  }

  //! The stream's clock at `now_us` (negative before its origin).
  [[nodiscard]] int32_t stream_time_us(uint32_t now_us) const { return static_cast<int32_t>(now_us - origin_us_); }
  [[nodiscard]] bool active() const { return active_; }
  [[nodiscard]] StreamKind kind() const { return kind_; }
  [[nodiscard]] uint8_t free() const { return static_cast<uint8_t>(capacity - count_); }
  [[nodiscard]] uint16_t late() const { return late_; }
  //! The tick at `tick_us` would need a row the host has not sent yet (the stream is not over and
  //! no row is at or after that time): an emulator without pacing waits for the host then.
  [[nodiscard]] bool starved(uint32_t tick_us) const {
    return active_ && !ended_ && (count_ == 0 || static_cast<int32_t>(row(count_ - 1).t_us) < stream_time_us(tick_us));
  }
  static constexpr uint8_t values_of(StreamKind k) { return k == StreamKind::twist ? twist_values : joint_values; }

 private:
  struct Row {
    uint32_t t_us = 0;
    Values v = {};
  };
  [[nodiscard]] const Row& row(uint8_t k) const { return rows_[(head_ + k) % capacity]; }
  void pop() {
    head_ = static_cast<uint8_t>((head_ + 1) % capacity);
    --count_;
  }
  // no row yet or any more: the last values driven (the host is late), or stop when the stream ended
  bool keep(Values& out) {
    if (ended_) {
      active_ = false;
      return false;
    }
    for (uint8_t k = 0; k < values_of(kind_); ++k) out[k] = last_[k];
    return true;
  }

  Row rows_[capacity];
  uint8_t head_ = 0, count_ = 0;
  uint16_t late_ = 0;
  bool active_ = false, ended_ = false;
  StreamKind kind_ = StreamKind::twist;
  uint32_t origin_us_ = 0;
  Values last_ = {};
};

} // namespace mainboard
