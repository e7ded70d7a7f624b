#include "rig/sim/valve.hpp"

#include <algorithm>

namespace rig::sim {

void valve_period_start(const ValveParams& p, ValveState& v, double duty_cmd, double t_s) {
  v.period_start_s = t_s;
  // normalized command saturated to [0, 1], then a first-order low-pass sampled once per period
  const double cmd = std::clamp(duty_cmd, 0.0, 1.0);
  const double a = p.filter_tau_s > 0 ? p.period_s / (p.filter_tau_s + p.period_s) : 1.0;
  v.filtered += a * (cmd - v.filtered);
  // the valve cannot open below min_duty and is fully open above max_duty
  double d = v.filtered;
  if (d < p.min_duty) d = 0;
  if (d > p.max_duty) d = 1;
  if (v.fault == ValveFault::stuck_open) d = 1;
  if (v.fault == ValveFault::stuck_closed) d = 0;
  v.duty = d;
}

bool valve_open_at(const ValveParams& p, const ValveState& v, double t_s) {
  if (v.duty <= 0) return false;
  if (v.duty >= 1) return true;
  return t_s < v.period_start_s + v.duty * p.period_s;
}

double valve_close_time(const ValveParams& p, const ValveState& v) {
  if (v.duty <= 0 || v.duty >= 1) return -1;
  return v.period_start_s + v.duty * p.period_s;
}

} // namespace rig::sim
