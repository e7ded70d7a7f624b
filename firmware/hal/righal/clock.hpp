#pragma once
// hal: the board's free-running clocks (Arduino's micros() and millis(), a Teensy's the same).
#include <stdint.h>

namespace righal {

//! Time since power-on. Each reading wraps after 2^32 of its unit (the microseconds after about
//! 71.6 min): users subtract two readings as uint32_t, never compare them.
class Clock {
 public:
  virtual uint32_t now_us() = 0; //!< microseconds, for control periods
  virtual uint32_t now_ms() = 0; //!< milliseconds, for timeouts and countdowns

 protected:
  ~Clock() = default;
};

} // namespace righal
