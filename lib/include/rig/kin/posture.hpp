#pragma once
// Body posture (height z, roll, pitch; the paper's z_r, alpha_r, beta_r) <-> each leg's non-rigid
// joint angles theta1, theta2, by the two-link inverse kinematics of a leg (paper Figure 5).
//
// Geometry: the body frame's origin is in the plane of the hip points, at height z above flat
// ground; the body is rotated by R = Ry(pitch) Rx(roll). As the paper keeps it (section 2.5),
// each wheel axle lies on its hip's axis (the body z axis through the hip point), at a depth s
// below the hip point; the wheel touches the ground one radius below its axle. Joint 1 sits on
// the hip axis joint1_below_hip_m below the hip point; theta1 is link 1's angle from the hip
// axis, theta2 link 2's angle relative to link 1 (0: straight leg).
#include <array>

#include "rig/kin/model.hpp"

namespace rig::kin {

//! Body height (m) and attitude (rad).
struct Posture {
  double z_m = 0;
  double roll_rad = 0;
  double pitch_rad = 0;
};

//! The two non-rigid joint angles of a leg.
struct LegJoints {
  double theta1_rad = 0;
  double theta2_rad = 0;
};

//! Depth of each wheel axle below its hip point, along the hip axis, for a posture.
std::array<double, leg_count> axle_depths(const Model& model, const Posture& posture);

//! Two-link IK of every leg; a pose outside a leg's reach or joint range is a data error that
//! names the leg and by how much (the caller adds the row's place).
std::array<LegJoints, leg_count> posture_to_joints(const Model& model, const Posture& posture);

//! Two-link FK of every leg, then the posture that puts the four wheels on the ground, by
//! Gauss-Newton on the four contact heights; `residual_m` is the RMS height error left.
Posture joints_to_posture(const Model& model, const std::array<LegJoints, leg_count>& joints, double& residual_m);

} // namespace rig::kin
