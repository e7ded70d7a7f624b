#pragma once
// The wheel-legged robot's board configurations from its model (rig/sim/wheel_leg_model.hpp): the
// main board's and a hip/wheel board's, in the boards' scalar type (double in sim-run wheel-leg,
// float on the emulated boards of --serve, as on the robot).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "hip/hip_app.hpp"
#include "mainboard/mainboard_app.hpp"
#include "rig/sim/wheel_leg_model.hpp"

namespace rig::sim {

//! The main board's: its period, the legs' places, the wheel, the steering range and the trackers
//! (the trackers on the true pose, as the SimTwo model's do; the served board has none and uses
//! its odometry).
template <class S>
mainboard::Config<S> main_board_config(const WheelLegModel& m) {
  mainboard::Config<S> c;
  c.period_s = S(m.boards.main_period_s);
  for (std::size_t l = 0; l < kin::leg_count; ++l) c.leg_position_m[l] = {S(m.kin.p_leg_body[l].x()), S(m.kin.p_leg_body[l].y())};
  c.wheel_radius_m = S(m.kin.wheel_radius_m);
  c.steering.min_rad = S(m.kin.steer_min_rad);
  c.steering.max_rad = S(m.kin.steer_max_rad);
  const WheelLegTracker& t = m.tracker;
  c.tracker = {S(t.speed_mps),      S(t.end_speed_mps),    S(t.line_slow_down_m), S(t.arc_slow_down_m),
               S(t.stop_tolerance_m), S(t.line_k_lateral), S(t.line_k_heading),   S(t.arc_k_lateral),
               S(t.arc_td_lateral_s), S(t.arc_k_heading),  S(t.arc_td_heading_s)};
  c.pose_tracker = {S(t.pose_k_position_1_s), S(t.pose_k_heading_1_s)};
  c.use_measured_pose = true;
  return c;
}

//! A hip/wheel board's: the hip's position loop and the wheel's speed loop of the model.
template <class S>
hip::Config<S> hip_board_config(const WheelLegModel& m) {
  hip::Config<S> c;
  const WheelLegBoards& b = m.boards;
  const S supply = S(m.supply_V);
  c.period_us = static_cast<std::uint32_t>(std::llround(b.hip_period_s * 1e6));
  c.supply_V = supply;
  c.hip_pid = {S(b.hip_kp_V_per_rad), S(0), S(b.hip_kd_Vs_per_rad), S(b.hip_derivative_filter_s), -supply, supply, S(0)};
  c.hip_rate_max_rad_s = S(m.kin.steer_rate_max_rad_s);
  c.hip_limit_rad = S(std::max(-m.kin.steer_min_rad, m.kin.steer_max_rad) + 0.26);
  c.wheel_pid = {S(b.wheel_kp_Vs_per_rad), S(b.wheel_ki_V_per_rad), S(0), S(0), -supply, supply, S(0)};
  c.wheel_feedforward_V_s = S(b.wheel_feedforward_Vs_per_rad);
  c.wheel_counts_per_turn = S(b.wheel_counts_per_turn);
  return c;
}

} // namespace rig::sim
