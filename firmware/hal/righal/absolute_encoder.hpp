#pragma once
// hal: an absolute rotary encoder: one turn in `resolution()` counts (the AS5048's 14 bits: 16384),
// the same reading for the same angle after every power-on.
#include <stdint.h>

namespace righal {

class AbsoluteEncoder {
 public:
  //! Counts per turn.
  virtual uint32_t resolution() = 0;
  //! The angle in counts, in [0, resolution()); false when the sensor did not answer or flagged
  //! its reading as invalid (an AS5048's magnet out of range).
  virtual bool read(uint32_t& counts) = 0;

 protected:
  ~AbsoluteEncoder() = default;
};

} // namespace righal
