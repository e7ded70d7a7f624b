#pragma once
// The LQI tracking law (thesis 4.2.4, A_ext = [A 0; -C 0]): u = -K_state (x - x_ref) - K_integral z,
// dz/dt = y_ref - y over the integrated outputs (x, y, theta); u = (Fx, Fy, tau) in the world frame.
#include <stddef.h>

#include "rigfw/planar_state.hpp"

namespace rigfw {

//! Gains of the law for 6 states (columns in PlanarState's vector order: x, y, theta, vx, vy,
//! omega), 3 inputs and 3 integrated outputs (x, y, theta).
template <class S>
struct LqiGains {
  S K_state[3][6] = {};
  S K_integral[3][3] = {};
};

//! The integrator of the law.
template <class S>
struct LqiState {
  S z[3] = {};
};

//! Clears the integrator (on entering RUNNING).
template <class S>
void lqi_reset(LqiState<S>& s) {
  for (S& v : s.z) v = S(0);
}

//! One control period of `dt_s`: writes u from the present integrator, then integrates the
//! output error forward (Euler, the board's own integration).
template <class S>
void lqi_step(const LqiGains<S>& g, LqiState<S>& s, const PlanarState<S>& state, const PlanarState<S>& ref, S dt_s,
              S (&u)[3]) {
  S x[6], x_ref[6];
  planar_to_vector(state, x);
  planar_to_vector(ref, x_ref);
  for (size_t r = 0; r < 3; ++r) {
    S acc = S(0);
    for (size_t c = 0; c < 6; ++c) acc -= g.K_state[r][c] * (x[c] - x_ref[c]);
    for (size_t c = 0; c < 3; ++c) acc -= g.K_integral[r][c] * s.z[c];
    u[r] = acc;
  }
  // integrated outputs are the first three states: x, y, theta
  for (size_t c = 0; c < 3; ++c) s.z[c] += dt_s * (x_ref[c] - x[c]);
}

} // namespace rigfw
