#include "rig/kin/body.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace rig::kin {

// eqs. (9)-(10), about a centre c: the lever arm of leg l is p_l - c
Eigen::Vector2d leg_velocity(const Eigen::Vector2d& p_leg_body, const Twist& twist, const Eigen::Vector2d& centre) {
  const Eigen::Vector2d r = p_leg_body - centre;
  return {twist.v - twist.omega * r.y(), twist.vn + twist.omega * r.x()};
}

std::array<Eigen::Vector2d, leg_count> leg_velocities(const Model& model, const Twist& twist, const Eigen::Vector2d& centre) {
  std::array<Eigen::Vector2d, leg_count> out;
  for (std::size_t l = 0; l < out.size(); ++l) out[l] = leg_velocity(model.p_leg_body[l], twist, centre);
  return out;
}

// eqs. (11)-(12)
WheelCommand wheel_command(const Eigen::Vector2d& v_leg) {
  return {std::atan2(v_leg.y(), v_leg.x()), std::hypot(v_leg.x(), v_leg.y())};
}

// the eight equations A q = b, q = (v, vn, omega), b = wheel speed times (cos theta0, sin theta0)
TwistEstimator::TwistEstimator(const Model& model, const Eigen::Vector2d& centre) {
  for (int l = 0; l < leg_count; ++l) {
    const Eigen::Vector2d r = model.p_leg_body[static_cast<std::size_t>(l)] - centre;
    a_.row(2 * l) << 1.0, 0.0, -r.y();
    a_.row(2 * l + 1) << 0.0, 1.0, r.x();
  }
  // A has full column rank when the legs are not all at one point (checked by parse_model)
  pinv_ = a_.colPivHouseholderQr().solve(Eigen::Matrix<double, 2 * leg_count, 2 * leg_count>::Identity());
}

Twist TwistEstimator::solve(const std::array<double, leg_count>& steer_rad, const std::array<double, leg_count>& wheel_mps,
                            double& residual_mps) const {
  Eigen::Matrix<double, 2 * leg_count, 1> b;
  for (int l = 0; l < leg_count; ++l) {
    const auto i = static_cast<std::size_t>(l);
    b(2 * l) = wheel_mps[i] * std::cos(steer_rad[i]);
    b(2 * l + 1) = wheel_mps[i] * std::sin(steer_rad[i]);
  }
  const Eigen::Vector3d q = pinv_ * b;
  residual_mps = (a_ * q - b).norm();
  return {q(0), q(1), q(2)};
}

} // namespace rig::kin
