#pragma once
// Reaction wheel speed command (thesis 5.1.3): the torque command, divided by the wheel's
// inertia and integrated over one period from the current speed, is the theoretical speed; the
// step from the current speed to it is limited by the acceleration ramp, and the new speed
// "replaces the previous value", so the integrator's state is the ramped speed itself and cannot
// run ahead of it (no wind-up). A 50 % duty cap bounds it. Chapter 7's cut-off disables the
// driver while the torque command and the angular velocity error are both small.
#include "rigfw/ramp.hpp"

namespace rigfw {

template <class S>
struct MotorConfig {
  S wheel_inertia_kgm2 = S(6.297e-4);    //!< disk plus rotor
  S accel_max_rad_s2 = S(10);            //!< ramp limit of the commanded speed (thesis 7.2.1)
  S speed_full_scale_rad_s = S(310);     //!< wheel speed the driver runs at 100 % duty
  S duty_max = S(0.5);                   //!< safety cap (thesis 5.1.3: 50 %, about 1480 rpm)
  //! true: 5.1.3 as read above; false: a separate theoretical speed integrated on its own, which
  //! the ramped speed chases (the other reading: it winds up while the ramp limits, see bench/chapter7.md)
  bool integrate_ramped = true;
  bool cutoff = false;                   //!< chapter 7's forced shutdown
  S cutoff_torque_Nm = S(0.01);          //!< below this |torque command| ...
  S cutoff_omega_error_rad_s = S(0.02);  //!< ... and this |omega error| the driver is disabled
};

//! Changing state: the theoretical speed of the last period and the ramped speed sent to the driver.
template <class S>
struct MotorState {
  S speed_target_rad_s = S(0);
  S speed_cmd_rad_s = S(0);
};

//! What goes to the driver's pins.
template <class S>
struct MotorOutput {
  bool enable = false;  //!< ENABLE pin
  bool reverse = false; //!< direction pin
  S duty = S(0);        //!< speed set value as PWM duty in [0, duty_max]
};

//! One control period: torque on the body `torque_Nm` (the wheel turns the other way).
template <class S>
MotorOutput<S> motor_step(const MotorConfig<S>& c, MotorState<S>& s, S torque_Nm, S omega_error_rad_s, S dt_s) {
  MotorOutput<S> out;
  // chapter 7: pull ENABLE low while both the torque command and the velocity error are small;
  // the wheel coasts at the speed last commanded, so both speeds are kept for the restart
  if (c.cutoff && (torque_Nm < c.cutoff_torque_Nm && -torque_Nm < c.cutoff_torque_Nm) &&
      (omega_error_rad_s < c.cutoff_omega_error_rad_s && -omega_error_rad_s < c.cutoff_omega_error_rad_s)) {
    out.enable = false;
    out.reverse = s.speed_cmd_rad_s < S(0);
    return out;
  }
  // the theoretical speed: reaction torque on the body is -I_w * dw/dt, integrated from the speed
  // last sent (5.1.3) or from its own last value (the wind-up reading), capped where duty caps
  const S speed_cap = c.duty_max * c.speed_full_scale_rad_s;
  const S from = c.integrate_ramped ? s.speed_cmd_rad_s : s.speed_target_rad_s;
  s.speed_target_rad_s = clamp(from - torque_Nm / c.wheel_inertia_kgm2 * dt_s, -speed_cap, speed_cap);
  // the speed sent follows it by at most accel_max * dt per period
  s.speed_cmd_rad_s = ramp_toward(s.speed_cmd_rad_s, s.speed_target_rad_s, c.accel_max_rad_s2 * dt_s);
  const S mag = s.speed_cmd_rad_s < S(0) ? -s.speed_cmd_rad_s : s.speed_cmd_rad_s;
  out.enable = true;
  out.reverse = s.speed_cmd_rad_s < S(0);
  out.duty = clamp(mag / c.speed_full_scale_rad_s, S(0), c.duty_max);
  return out;
}

//! Clears the motor state (on entering RUNNING or stopping).
template <class S>
void motor_reset(MotorState<S>& s) {
  s = MotorState<S>{};
}

} // namespace rigfw
