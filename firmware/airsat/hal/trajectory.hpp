#pragma once
// hal: the stored reference trajectory (thesis 5.1.1: exported into the board's memory).

namespace righal {

template <class S>
class Trajectory {
 public:
  //! The reference state (x, y, theta, vx, vy, omega) at `t_s` seconds into the run; false once
  //! `t_s` is past the trajectory's end.
  virtual bool at(S t_s, S (&state)[6]) = 0;

 protected:
  ~Trajectory() = default;
};

} // namespace righal
