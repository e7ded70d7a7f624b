#pragma once
// Planar frame changes (thesis 4.2.4: the LQI forces are in the world frame and must be rotated
// into the body with the measured heading).

namespace rigfw {

//! A planar vector.
template <class S>
struct Vec2 {
  S x = S(0);
  S y = S(0);
};

//! f_body = R(theta)^T f_world, given cos and sin of the heading.
template <class S>
constexpr Vec2<S> world_to_body(Vec2<S> f_world, S cos_theta, S sin_theta) {
  return {cos_theta * f_world.x + sin_theta * f_world.y, -sin_theta * f_world.x + cos_theta * f_world.y};
}

//! f_world = R(theta) f_body.
template <class S>
constexpr Vec2<S> body_to_world(Vec2<S> f_body, S cos_theta, S sin_theta) {
  return {cos_theta * f_body.x - sin_theta * f_body.y, sin_theta * f_body.x + cos_theta * f_body.y};
}

} // namespace rigfw
