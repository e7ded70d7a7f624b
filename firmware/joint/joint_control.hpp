#pragma once
// The non-rigid joint's discrete LQI (paper section 2.4.3: a state-space controller designed
// on a ZOH model of motor and joint) as a rigfw::state_space controller. States of the joint model
// x = (theta_j, omega_j, theta_m): link angle and rate, motor-side angle; input u (V).
//   u[k] = -K_state (x[k] - x_ref[k]) - K_integral z[k],   z[k+1] = z[k] + T (theta_ref - theta_j)
// with x_ref = (theta_ref, omega_ref, theta_ref): at rest the spring is relaxed, theta_m = theta_j.
// As a state-space controller, state z, inputs v = (theta_ref, omega_ref, theta_j, omega_j, theta_m):
//   A = 1,  B = T (1, 0, -1, 0, 0),  C = -K_integral,
//   D = (K_s0 + K_s2, K_s1, -K_s0, -K_s1, -K_s2)
// and u limited to the driver's supply, the integrator held while it is (anti-windup).
// The board measures theta_j and theta_m only: omega_j is the backward difference of theta_j over
// T (joint_app.hpp), so the loop that runs holds the last theta_j as one more state, and its poles
// are not those of the design's A - B K but the ones lqi-gains reports as board_loop_poles.
#include "rigfw/state_space.hpp"

namespace joint {

//! The gains `lqi-gains design joint1-lqi` (the upper joint) or `joint2-lqi` (the lower) writes (rig.gains/1 or its C header: K_STATE, K_INTEGRAL),
//! designed at the board's control period.
template <class S>
struct Gains {
  S K_state[3] = {}; //!< on theta_j, omega_j, theta_m
  S K_integral = S(0);
};

//! The controller's inputs v, in order.
enum Input : unsigned { in_theta_ref = 0, in_omega_ref = 1, in_theta_j = 2, in_omega_j = 3, in_theta_m = 4, input_count = 5 };

template <class S>
using Controller = rigfw::StateSpaceConfig<S, 1, input_count, 1>;

//! The state-space form of the law above, for period `period_s` and output limit +-`u_max_V`.
template <class S>
Controller<S> controller(const Gains<S>& g, S period_s, S u_max_V) {
  Controller<S> c;
  c.A[0][0] = S(1);
  c.B[0][in_theta_ref] = period_s;
  c.B[0][in_theta_j] = -period_s;
  c.C[0][0] = -g.K_integral;
  c.D[0][in_theta_ref] = g.K_state[0] + g.K_state[2];
  c.D[0][in_omega_ref] = g.K_state[1];
  c.D[0][in_theta_j] = -g.K_state[0];
  c.D[0][in_omega_j] = -g.K_state[1];
  c.D[0][in_theta_m] = -g.K_state[2];
  c.limited = true;
  c.u_min[0] = -u_max_V;
  c.u_max[0] = u_max_V;
  c.hold_when_limited = true;
  return c;
}

} // namespace joint
