#pragma once
// hal: a DC motor driver's three inputs, ENABLE, direction and a PWM duty. On an H-bridge (the
// joints' DRV8871, paper section 2.2) the duty is the fraction of the supply voltage applied;
// on a speed-controlled driver (Airsat's DEC 50/5, thesis 5.1.3) it is the speed set value.

namespace righal {

template <class S>
class MotorDriver {
 public:
  //! ENABLE (false: outputs off, the motor coasts), direction (true: reverse) and duty in [0, 1].
  virtual void set(bool enable, bool reverse, S duty) = 0;

 protected:
  ~MotorDriver() = default;
};

} // namespace righal
