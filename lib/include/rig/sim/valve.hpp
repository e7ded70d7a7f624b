#pragma once
// The solenoid valve as the thesis models it (4.2.3, Figure 4.8): each PWM period the commanded
// duty is saturated to [0, 1] and low-pass filtered; below min_duty the valve does not open, above
// max_duty it stays fully open. Within the period the valve is open from its start for duty * T.

namespace rig::sim {

enum class ValveFault { none, stuck_open, stuck_closed };

struct ValveState {
  double filtered = 0;       //!< low-pass filtered duty
  double duty = 0;           //!< effective duty of the present period
  double period_start_s = 0; //!< start of the present period
  ValveFault fault = ValveFault::none;
};

struct ValveParams {
  double period_s, min_duty, max_duty, filter_tau_s;
};

//! A new PWM period begins at `t_s` with the board's latest command `duty_cmd`.
void valve_period_start(const ValveParams& p, ValveState& v, double duty_cmd, double t_s);
//! True when the valve passes gas at `t_s` (inside the present period).
bool valve_open_at(const ValveParams& p, const ValveState& v, double t_s);
//! The moment the valve closes in its present period (its PWM edge), or a negative value when it
//! does not close inside the period.
double valve_close_time(const ValveParams& p, const ValveState& v);

} // namespace rig::sim
