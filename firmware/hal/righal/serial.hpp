#pragma once
// hal: a serial line (the monitor's commands in and messages out, or a bus to the main board).
#include <stddef.h>

namespace righal {

class Serial {
 public:
  //! The next received byte, or -1 when none is waiting.
  virtual int read() = 0;
  //! Queues up to `size` bytes for sending without blocking and returns how many it took (from the
  //! front of `data`); fewer than `size` when the transmit buffer is full, the rest is the caller's.
  virtual size_t write(const char* data, size_t size) = 0;

 protected:
  ~Serial() = default;
};

} // namespace righal
