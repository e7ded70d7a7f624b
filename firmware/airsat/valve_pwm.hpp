#pragma once
// Thruster valve commands (thesis 5.1.3): each body force component opens the valve on its sign's
// side, with a PWM duty proportional to the force over the pair of nozzles that valve feeds.
#include <stdint.h>

#include "rigfw/ramp.hpp"
#include "rigfw/rotation.hpp"

namespace rigfw {

//! The four valves by the body direction their thrust pushes; the numbers are PWM channels.
enum Valve : uint8_t { valve_plus_x = 0, valve_minus_x = 1, valve_plus_y = 2, valve_minus_y = 3 };
constexpr uint8_t valve_count = 4;

template <class S>
struct ValveConfig {
  S nozzle_thrust_N = S(0.6); //!< thrust of one nozzle fully open at the nominal supply
  S nozzles_per_valve = S(2); //!< each valve feeds a pair of nozzles (thesis 3.1.4, 5.1.3)
};

//! Duties in [0, 1] of the four valves for a force in the body frame; the opposite valve is shut.
template <class S>
void valve_duties(const ValveConfig<S>& c, Vec2<S> f_body, S (&duty)[valve_count]) {
  const S full = c.nozzle_thrust_N * c.nozzles_per_valve;
  const auto d = [&](S f) { return full > S(0) ? clamp(f / full, S(0), S(1)) : S(0); };
  duty[valve_plus_x] = f_body.x > S(0) ? d(f_body.x) : S(0);
  duty[valve_minus_x] = f_body.x < S(0) ? d(-f_body.x) : S(0);
  duty[valve_plus_y] = f_body.y > S(0) ? d(f_body.y) : S(0);
  duty[valve_minus_y] = f_body.y < S(0) ? d(-f_body.y) : S(0);
}

} // namespace rigfw
