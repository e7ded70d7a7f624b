#pragma once
// The gains the wheel-legged robot's spring-joint boards run (firmware/joint): each joint's design
// as the model names it (boards.joint1_design, joint2_design), solved at load by lqi-gains' code.
#include "joint/joint_control.hpp"
#include "rig/sim/wheel_leg_model.hpp"

namespace rig::sim {

//! The LQI of joint `joint` (0 the upper, 1 the lower) of every leg; a design that is not discrete
//! at the joint boards' period, or not one input on (theta_j, omega_j, theta_m) with one integrator,
//! is a data error naming it.
joint::Gains<double> wheel_leg_joint_gains(const WheelLegModel& m, int joint);

} // namespace rig::sim
