#pragma once
// The state of a body moving in the plane: pose (x, y, theta) and twist (vx, vy, omega) in the
// world frame, the six states of a planar free-flyer (thesis 4.2.4) and of the wheel-legged body
// (paper section 2.5). Named members in board code; the vector order, where a gain matrix
// needs one, is the one written here.

namespace rigfw {

template <class S>
struct PlanarState {
  S x = S(0);     //!< position along the world x axis (m)
  S y = S(0);     //!< position along the world y axis (m)
  S theta = S(0); //!< heading (rad)
  S vx = S(0);    //!< velocity along x (m/s)
  S vy = S(0);    //!< velocity along y (m/s)
  S omega = S(0); //!< heading rate (rad/s)
};

//! The state as the vector (x, y, theta, vx, vy, omega), the column order of a 6-state gain.
template <class S>
constexpr void planar_to_vector(const PlanarState<S>& s, S (&v)[6]) {
  v[0] = s.x;
  v[1] = s.y;
  v[2] = s.theta;
  v[3] = s.vx;
  v[4] = s.vy;
  v[5] = s.omega;
}

//! The state from the vector (x, y, theta, vx, vy, omega).
template <class S>
constexpr PlanarState<S> planar_from_vector(const S (&v)[6]) {
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

} // namespace rigfw
