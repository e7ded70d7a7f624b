#pragma once
// Body twist <-> wheel velocities of the wheel-legged robot (paper section 2.5, eqs. (9)-(12)).
#include <array>

#include <Eigen/Core>

#include "rig/kin/model.hpp"

namespace rig::kin {

//! Body twist in the body frame: v along x, vn along y (m/s), omega about z (rad/s), of the
//! reference point (the body origin, or a chosen centre of rotation).
struct Twist {
  double v = 0;
  double vn = 0;
  double omega = 0;
};

//! Velocity of the contact point at p_leg_body, eqs. (9)-(10) with the twist given at `centre`:
//! v_x = v - omega (y - c_y), v_y = vn + omega (x - c_x).
Eigen::Vector2d leg_velocity(const Eigen::Vector2d& p_leg_body, const Twist& twist, const Eigen::Vector2d& centre);

//! Each leg's contact velocity for a twist (eqs. (9)-(10) for every leg of the model).
std::array<Eigen::Vector2d, leg_count> leg_velocities(const Model& model, const Twist& twist, const Eigen::Vector2d& centre);

//! Steering angle and rim speed of one wheel.
struct WheelCommand {
  double steer_rad = 0;  //!< theta0, eq. (12)
  double wheel_mps = 0;  //!< rim speed, eq. (11)
};

//! Eqs. (11)-(12): |v| and atan2(v_y, v_x).
WheelCommand wheel_command(const Eigen::Vector2d& v_leg);

//! Least-squares body twist from measured steering angles and rim speeds (odometry): the
//! eight equations (9)-(10) of the four legs solved together.
class TwistEstimator {
 public:
  TwistEstimator(const Model& model, const Eigen::Vector2d& centre);
  //! The twist and the residual norm |A q - b| (m/s) of the eight equations (a slip indicator).
  Twist solve(const std::array<double, leg_count>& steer_rad, const std::array<double, leg_count>& wheel_mps,
              double& residual_mps) const;

 private:
  Eigen::Matrix<double, 2 * leg_count, 3> a_;
  Eigen::Matrix<double, 3, 2 * leg_count> pinv_;
};

} // namespace rig::kin
