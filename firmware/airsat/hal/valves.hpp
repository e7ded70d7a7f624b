#pragma once
// hal: the four thruster valves, each a PWM output (thesis 6.1.3).
#include <stdint.h>

namespace righal {

template <class S>
class Valves {
 public:
  //! Duty in [0, 1] of valve `channel` (0..3: +x, -x, +y, -y), from the next PWM period on.
  virtual void set_duty(uint8_t channel, S duty) = 0;

 protected:
  ~Valves() = default;
};

} // namespace righal
