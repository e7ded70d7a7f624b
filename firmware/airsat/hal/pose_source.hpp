#pragma once
// hal: an external pose measurement (an ideal sensor in simulation, or a tracking system).
#include "rigfw/planar_state.hpp"
#include "righal/sample_source.hpp"

namespace righal {

//! Pose and twist in the world frame.
template <class S>
struct PoseSample {
  rigfw::PlanarState<S> state;
};

//! read(): the latest measurement; false when none is available.
template <class S>
using PoseSource = SampleSource<PoseSample<S>>;

} // namespace righal
