#pragma once
// hal: an external pose measurement (an ideal sensor in simulation, or a tracking system).
#include "rigfw/planar_state.hpp"

namespace righal {

//! Pose and twist in the world frame.
template <class S>
struct PoseSample {
  rigfw::PlanarState<S> state;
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
