#pragma once
// PID with a filtered derivative and anti-windup, for the hip joints' position loops and the
// wheels' speed loops of the wheel-legged robot (paper sections 2.4 and 3). Portable core:
// no heap, no exceptions; S is float on the boards, double in tests.
//   u = kp e + I + D,  e = setpoint - measurement
//   D: kd s / (tf s + 1) acting on -measurement (no kick on a setpoint step), backward Euler
//   I: ki e integrated; on saturation either back-calculation (kaw > 0: dI += kaw (u - u_raw) dt)
//      or conditional integration (kaw = 0: no integration that drives further into the limit)

namespace rigfw {

//! Gains and limits of a PID loop (read-only during a run).
template <class S>
struct PidConfig {
  S kp = S(0);                //!< proportional gain
  S ki = S(0);                //!< integral gain (1/s)
  S kd = S(0);                //!< derivative gain (s)
  S derivative_filter_s = S(0); //!< time constant tf of the derivative filter (0: unfiltered)
  S output_min = S(-1e30);    //!< lower limit of u
  S output_max = S(1e30);     //!< upper limit of u
  S kaw = S(0);               //!< back-calculation gain (1/s); 0 selects conditional integration
};

//! What a PID loop remembers between periods.
template <class S>
struct PidState {
  S integral = S(0);          //!< I
  S derivative = S(0);        //!< the filtered derivative term D
  S last_measurement = S(0);
  bool primed = false;        //!< false until the first step (no derivative kick at start)
  bool saturated = false;     //!< the last output was limited
};

//! Clears the state (on enabling the loop).
template <class S>
void pid_reset(PidState<S>& s) {
  s = PidState<S>{};
}

//! One period of dt_s (> 0): returns the limited output u.
template <class S>
S pid_step(const PidConfig<S>& c, PidState<S>& s, S setpoint, S measurement, S dt_s) {
  const S e = setpoint - measurement;
  // filtered derivative of -measurement: (tf + dt) D_k = tf D_{k-1} - kd (y_k - y_{k-1})
  if (s.primed) {
    const S dy = measurement - s.last_measurement;
    s.derivative = (c.derivative_filter_s * s.derivative - c.kd * dy) / (c.derivative_filter_s + dt_s);
  } else {
    s.derivative = S(0);
    s.primed = true;
  }
  s.last_measurement = measurement;
  // tentative integral, raw and limited output
  const S candidate = s.integral + c.ki * e * dt_s;
  const S raw = c.kp * e + candidate + s.derivative;
  const S u = raw > c.output_max ? c.output_max : (raw < c.output_min ? c.output_min : raw);
  s.saturated = u != raw;
  if (c.kaw > S(0)) {
    // back-calculation: bleed the integral by the excess over the limit
    s.integral = candidate + c.kaw * (u - raw) * dt_s;
  } else if (!s.saturated || (raw > c.output_max && e * c.ki < S(0)) || (raw < c.output_min && e * c.ki > S(0))) {
    // conditional integration: integrate unless that pushes further into the limit
    s.integral = candidate;
  }
  return u;
}

} // namespace rigfw
