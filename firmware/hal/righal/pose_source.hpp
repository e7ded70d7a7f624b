#pragma once
// hal: an external pose measurement (an ideal sensor in simulation, or a tracking system).

namespace righal {

//! Pose and twist in the world frame: x, y, theta, vx, vy, omega.
template <class S>
struct PoseSample {
  S state[6] = {};
};

template <class S>
class PoseSource {
 public:
  //! The latest measurement; false when none is available.
  virtual bool read(PoseSample<S>& sample) = 0;

 protected:
  ~PoseSource() = default;
};

} // namespace righal
