#pragma once
// hal: the board's millisecond clock.
#include <stdint.h>

namespace righal {

//! Milliseconds since power-on; wraps after 2^32 ms (users subtract, never compare).
class Clock {
 public:
  virtual uint32_t now_ms() = 0;

 protected:
  ~Clock() = default;
};

} // namespace righal
