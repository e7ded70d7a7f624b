#include "rig/kin/posture.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "rig/io/error.hpp"

namespace rig::kin {

namespace {

// height of the hip point above the body origin's plane after the rotation, and the hip axis'
// vertical component: (R p).z = -x sin(pitch) + y sin(roll) cos(pitch), (R e_z).z = cos(roll) cos(pitch)
double hip_height(const Eigen::Vector2d& p, double roll, double pitch) {
  return -p.x() * std::sin(pitch) + p.y() * std::sin(roll) * std::cos(pitch);
}

void check_range(int leg, const char* name, double value, double lo, double hi) {
  if (value < lo)
    fail_data(fmt::format("leg {}: {} = {:.6g} rad is below its range [{:.6g}, {:.6g}] by {:.6g} rad", leg, name, value, lo, hi, lo - value));
  if (value > hi)
    fail_data(fmt::format("leg {}: {} = {:.6g} rad is above its range [{:.6g}, {:.6g}] by {:.6g} rad", leg, name, value, lo, hi, value - hi));
}

} // namespace

std::array<double, leg_count> axle_depths(const Model& model, const Posture& posture) {
  if (!(std::fabs(posture.roll_rad) < std::numbers::pi / 2) || !(std::fabs(posture.pitch_rad) < std::numbers::pi / 2))
    fail_data(fmt::format("roll {:.6g} rad, pitch {:.6g} rad: expected each within (-pi/2, pi/2)", posture.roll_rad, posture.pitch_rad));
  const double axis_z = std::cos(posture.roll_rad) * std::cos(posture.pitch_rad);
  std::array<double, leg_count> s{};
  for (std::size_t l = 0; l < s.size(); ++l) {
    // hip point at z + (R p).z; the axle s along the axis below it at wheel-radius height
    const double hip_z = posture.z_m + hip_height(model.p_leg_body[l], posture.roll_rad, posture.pitch_rad);
    s[l] = (hip_z - model.wheel_radius_m) / axis_z;
  }
  return s;
}

std::array<LegJoints, leg_count> posture_to_joints(const Model& model, const Posture& posture) {
  const auto s = axle_depths(model, posture);
  const double l1 = model.link1_m, l2 = model.link2_m;
  std::array<LegJoints, leg_count> out;
  for (int leg = 0; leg < leg_count; ++leg) {
    // distance from joint 1 to the axle, straight down the hip axis
    const double d = s[static_cast<std::size_t>(leg)] - model.joint1_below_hip_m;
    if (d > l1 + l2)
      fail_data(fmt::format("leg {} cannot reach the ground: its axle is {:.6g} m from joint 1, {:.6g} m beyond the "
                            "legs' {:.6g} m; lower z or level the body",
                            leg, d, d - (l1 + l2), l1 + l2));
    if (d < std::fabs(l1 - l2))
      fail_data(fmt::format("leg {} cannot fold that far: its axle is {:.6g} m from joint 1, {:.6g} m short of the "
                            "links' {:.6g} m; raise z or level the body",
                            leg, d, std::fabs(l1 - l2) - d, std::fabs(l1 - l2)));
    // law of cosines for the knee, then link 1 so that the axle lies on the hip axis
    const double c2 = std::clamp((d * d - l1 * l1 - l2 * l2) / (2 * l1 * l2), -1.0, 1.0);
    const double theta2 = model.knee_sign * std::acos(c2);
    const double theta1 = -std::atan2(l2 * std::sin(theta2), l1 + l2 * std::cos(theta2));
    check_range(leg, "theta1", theta1, model.theta1_min_rad, model.theta1_max_rad);
    check_range(leg, "theta2", theta2, model.theta2_min_rad, model.theta2_max_rad);
    out[static_cast<std::size_t>(leg)] = {theta1, theta2};
  }
  return out;
}

Posture joints_to_posture(const Model& model, const std::array<LegJoints, leg_count>& joints, double& residual_m) {
  // FK: each axle's depth along its hip axis (its offset across the axis, zero by the IK, is not used)
  std::array<double, leg_count> s{};
  double mean_s = 0;
  for (std::size_t l = 0; l < s.size(); ++l) {
    const auto& j = joints[l];
    s[l] = model.joint1_below_hip_m + model.link1_m * std::cos(j.theta1_rad) + model.link2_m * std::cos(j.theta1_rad + j.theta2_rad);
    mean_s += s[l] / leg_count;
  }
  // Gauss-Newton on f_l = z + (R p_l).z - s_l (R e_z).z - r = 0 over q = (z, roll, pitch)
  Eigen::Vector3d q(mean_s + model.wheel_radius_m, 0.0, 0.0);
  Eigen::Matrix<double, leg_count, 1> f;
  for (int iter = 0; iter < 50; ++iter) {
    Eigen::Matrix<double, leg_count, 3> jac;
    const double cr = std::cos(q(1)), sr = std::sin(q(1)), cp = std::cos(q(2)), sp = std::sin(q(2));
    for (int l = 0; l < leg_count; ++l) {
      const auto& p = model.p_leg_body[static_cast<std::size_t>(l)];
      const double sl = s[static_cast<std::size_t>(l)];
      f(l) = q(0) - p.x() * sp + p.y() * sr * cp - sl * cr * cp - model.wheel_radius_m;
      jac.row(l) << 1.0, p.y() * cr * cp + sl * sr * cp, -p.x() * cp - p.y() * sr * sp + sl * cr * sp;
    }
    const Eigen::Vector3d step = jac.colPivHouseholderQr().solve(-f);
    q += step;
    if (step.norm() < 1e-15 * (1.0 + q.norm())) break;
  }
  // the residual at the final q
  const double cr = std::cos(q(1)), sr = std::sin(q(1)), cp = std::cos(q(2)), sp = std::sin(q(2));
  double sum = 0;
  for (int l = 0; l < leg_count; ++l) {
    const auto& p = model.p_leg_body[static_cast<std::size_t>(l)];
    const double fl = q(0) - p.x() * sp + p.y() * sr * cp - s[static_cast<std::size_t>(l)] * cr * cp - model.wheel_radius_m;
    sum += fl * fl;
  }
  residual_m = std::sqrt(sum / leg_count);
  return {q(0), q(1), q(2)};
}

} // namespace rig::kin
