#include "rig/kin/odometry.hpp"

#include <cmath>

namespace rig::kin {

void integrate_twist(Pose& pose, const Twist& twist, double dt_s) {
  // displacement in the body frame at the start of the step: the exponential of the twist on SE(2)
  const double dth = twist.omega * dt_s;
  double a = 0, b = 0; // sin(dth)/dth and (1 - cos(dth))/dth
  if (std::fabs(dth) < 1e-4) {
    const double d2 = dth * dth;
    a = 1.0 - d2 / 6.0 + d2 * d2 / 120.0;
    b = dth / 2.0 - dth * d2 / 24.0;
  } else {
    a = std::sin(dth) / dth;
    b = (1.0 - std::cos(dth)) / dth;
  }
  const double dx = (a * twist.v - b * twist.vn) * dt_s;
  const double dy = (b * twist.v + a * twist.vn) * dt_s;
  // rotate into the world and add
  const double c = std::cos(pose.theta_rad), s = std::sin(pose.theta_rad);
  pose.x_m += c * dx - s * dy;
  pose.y_m += s * dx + c * dy;
  pose.theta_rad += dth;
}

// v_origin = v_centre + omega x (origin - centre)
Twist twist_at_origin(const Twist& t, const Eigen::Vector2d& centre) {
  return {t.v + t.omega * centre.y(), t.vn - t.omega * centre.x(), t.omega};
}

} // namespace rig::kin
