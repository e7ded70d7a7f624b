#pragma once
// Position from integrating the IMU's accelerations (thesis 5.1.2): the body accelerations are
// rotated into the world by the estimated heading and integrated twice. It drifts with every bias,
// as the thesis found.
#include "rigfw/rotation.hpp"

namespace rigfw {

template <class S>
struct DeadReckoning {
  Vec2<S> p_world; //!< position (m)
  Vec2<S> v_world; //!< velocity (m/s)
};

//! One sample of body acceleration (m/s^2) at heading cos/sin, over `dt_s` (semi-implicit Euler).
template <class S>
void dead_reckoning_update(DeadReckoning<S>& d, Vec2<S> a_body, S cos_theta, S sin_theta, S dt_s) {
  const Vec2<S> a = body_to_world(a_body, cos_theta, sin_theta);
  d.v_world.x += a.x * dt_s;
  d.v_world.y += a.y * dt_s;
  d.p_world.x += d.v_world.x * dt_s;
  d.p_world.y += d.v_world.y * dt_s;
}

} // namespace rigfw
