#pragma once
// Dead reckoning: the planar pose of the body origin in the world from body twists over time.
#include "rig/kin/body.hpp"

namespace rig::kin {

//! Pose of the body origin in the world frame.
struct Pose {
  double x_m = 0;
  double y_m = 0;
  double theta_rad = 0;
};

//! Moves `pose` by the body-frame twist of the body origin held for dt_s: the exact arc of a
//! constant twist (a straight line when omega is 0).
void integrate_twist(Pose& pose, const Twist& twist_origin, double dt_s);

//! The body origin's twist from the twist of a point `centre` of the body.
Twist twist_at_origin(const Twist& twist_at_centre, const Eigen::Vector2d& centre);

} // namespace rig::kin
