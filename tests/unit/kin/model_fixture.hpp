#pragma once
// A model with the paper's leg layout (Table 6: leg 0 at (a, -b), 1 (a, b), 2 (-a, b), 3 (-a, -b))
// and round numbers, so hand-worked expectations do not depend on share/rig's estimates.
#include <numbers>

#include "rig/kin/model.hpp"

namespace rig::kin::test {

inline constexpr double a_m = 0.375;
inline constexpr double b_m = 0.2125;

inline Model table6_model() {
  Model m;
  m.p_leg_body = {{{a_m, -b_m}, {a_m, b_m}, {-a_m, b_m}, {-a_m, -b_m}}};
  m.wheel_radius_m = 0.05;
  m.wheel_gear_ratio = 43.8;
  m.wheel_max_speed_mps = 1.0;
  m.hip_belt_ratio = 4;
  m.hip_gear_ratio = 70;
  m.steer_min_rad = -std::numbers::pi;
  m.steer_max_rad = std::numbers::pi;
  m.steer_rate_max_rad_s = 3.0;
  m.joint1_below_hip_m = 0.05;
  m.link1_m = 0.165;
  m.link2_m = 0.160;
  m.theta1_min_rad = -1.5;
  m.theta1_max_rad = 1.5;
  m.theta2_min_rad = -2.26;
  m.theta2_max_rad = 0;
  m.knee_sign = -1;
  return m;
}

} // namespace rig::kin::test
