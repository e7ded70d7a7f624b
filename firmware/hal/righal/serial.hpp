#pragma once
// hal: the serial monitor line (commands in, messages out).
#include <stddef.h>

namespace righal {

class Serial {
 public:
  //! The next received byte, or -1 when none is waiting.
  virtual int read() = 0;
  //! Queues bytes for sending; may drop them when the line is busy.
  virtual void write(const char* data, size_t size) = 0;

 protected:
  ~Serial() = default;
};

} // namespace righal
