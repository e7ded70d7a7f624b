#pragma once
// A discrete state-space controller, as the non-rigid joints of the wheel-legged robot run
// (paper section 2.4.3: designed on a ZOH model of motor and joint):
//   xc[k+1] = A xc[k] + B v[k],  u[k] = C xc[k] + D v[k],  u limited to [u_min, u_max]
// where v is the controller's input vector (e.g. reference and measured angles). With N = 0
// states it is a static gain u = D v (full state feedback: D = [K -K] on (x_ref, x)).
// Portable core: no heap, no exceptions, fixed sizes; S is float on the boards.
#include <stddef.h>

namespace rigfw {

//! The matrices and output limits of a controller with N states, NV inputs and NU outputs.
template <class S, size_t N, size_t NV, size_t NU>
struct StateSpaceConfig {
  S A[N > 0 ? N : 1][N > 0 ? N : 1] = {};
  S B[N > 0 ? N : 1][NV] = {};
  S C[NU][N > 0 ? N : 1] = {};
  S D[NU][NV] = {};
  S u_min[NU] = {};
  S u_max[NU] = {};
  bool limited = false;       //!< apply u_min/u_max
  bool hold_when_limited = false; //!< anti-windup: keep xc when an output is limited
};

//! The controller's state vector.
template <class S, size_t N>
struct StateSpaceState {
  S x[N > 0 ? N : 1] = {};
  bool limited = false;       //!< some output was limited in the last step
};

//! Clears the state.
template <class S, size_t N>
void state_space_reset(StateSpaceState<S, N>& s) {
  s = StateSpaceState<S, N>{};
}

//! One period: writes u from the present state and input, then advances the state.
template <class S, size_t N, size_t NV, size_t NU>
void state_space_step(const StateSpaceConfig<S, N, NV, NU>& c, StateSpaceState<S, N>& s, const S (&v)[NV], S (&u)[NU]) {
  // u = C x + D v, limited
  s.limited = false;
  for (size_t r = 0; r < NU; ++r) {
    S acc = S(0);
    for (size_t k = 0; k < N; ++k) acc += c.C[r][k] * s.x[k];
    for (size_t k = 0; k < NV; ++k) acc += c.D[r][k] * v[k];
    if (c.limited) {
      if (acc > c.u_max[r]) {
        acc = c.u_max[r];
        s.limited = true;
      } else if (acc < c.u_min[r]) {
        acc = c.u_min[r];
        s.limited = true;
      }
    }
    u[r] = acc;
  }
  if (N == 0 || (s.limited && c.hold_when_limited)) return;
  // x <- A x + B v
  S next[N > 0 ? N : 1] = {};
  for (size_t r = 0; r < N; ++r) {
    S acc = S(0);
    for (size_t k = 0; k < N; ++k) acc += c.A[r][k] * s.x[k];
    for (size_t k = 0; k < NV; ++k) acc += c.B[r][k] * v[k];
    next[r] = acc;
  }
  for (size_t r = 0; r < N; ++r) s.x[r] = next[r];
}

} // namespace rigfw
