#pragma once
// hal: the reaction wheel's speed-controlled driver (DEC 50/5: ENABLE, direction, speed set value).

namespace righal {

template <class S>
class MotorDriver {
 public:
  //! ENABLE pin, direction pin, and the speed set value as a PWM duty in [0, 1].
  virtual void set(bool enable, bool reverse, S duty) = 0;

 protected:
  ~MotorDriver() = default;
};

} // namespace righal
