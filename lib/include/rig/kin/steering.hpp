#pragma once
// Steering that real drives need: desaturation, the robot-wide flip decision, hip range, hold on
// stop, legs at the instantaneous centre of rotation, and steering rates above the hip's limit.
#include <array>
#include <optional>

#include <Eigen/Core>

#include "rig/kin/body.hpp"
#include "rig/kin/model.hpp"

namespace rig::kin {

//! What the steering remembers between rows: the hip angles commanded last and when.
struct SteerState {
  std::array<double, leg_count> steer_rad{}; //!< last commanded hip angles (start: 0, straight ahead)
  std::optional<double> t_s;                 //!< time of the last row, if the input has one
};

//! Settings of the steering step.
struct SteerOptions {
  Eigen::Vector2d centre{0.0, 0.0}; //!< the point the twist is given at (body frame)
  double hold_speed_mps = 1e-6;     //!< a wheel slower than this has no direction: its hip holds
};

//! One row's commands and what happened on the way.
struct SteerCommand {
  std::array<double, leg_count> steer_rad{};  //!< hip angle to command, inside the hip's range
  std::array<double, leg_count> wheel_mps{};  //!< rim speed, negative when the wheel runs reversed
  std::array<bool, leg_count> at_icr{};       //!< contact point at the instantaneous centre: hip held
  std::array<bool, leg_count> over_rate{};    //!< hip would turn faster than its limit (needs t)
  double scale = 1.0;                         //!< factor the twist was scaled by to keep wheels in limit
  Twist twist;                                //!< the twist the commands give (scaled)
};

//! Factor in (0, 1] that brings the fastest wheel to the model's maximum speed.
double desaturation_scale(const Model& model, const std::array<Eigen::Vector2d, leg_count>& v_legs);

//! Chooses, as one decision for the whole robot, for every moving leg theta0 or theta0 + pi with
//! the wheel reversed, and the hip angle in range nearest the current one: of the 16 choices with
//! every hip in range, the one with the fewest hips turning more than pi/2 (none, unless a stop
//! forces it), then the smallest largest move (ties, such as every leg turning exactly pi/2, are
//! settled for all legs alike), then the fewest reversed wheels, then the least total move.
//! `moving[l]` false keeps leg l where it is.
void choose_steering(const Model& model, const std::array<double, leg_count>& current_rad,
                     const std::array<WheelCommand, leg_count>& wanted, const std::array<bool, leg_count>& moving,
                     std::array<double, leg_count>& steer_rad, std::array<double, leg_count>& wheel_mps);

//! One row: twist (at options.centre) -> each leg's steering and rim speed, updating the state.
SteerCommand steer(const Model& model, const SteerOptions& options, SteerState& state, const Twist& twist,
                   std::optional<double> t_s);

} // namespace rig::kin
