#pragma once
// The hip/wheel board's parameters: described in share/rig/hip-params.json, which the build turns
// into hip/param_layout.hpp (cmake/ParamLayout.cmake), kept by a rigfw::ParamStore in two flash
// rows and read into the app's Config. Layout 1: no earlier layout to migrate.
#include <stdint.h>

#include "hip/hip_app.hpp"
#include "hip/param_layout.hpp"
#include "rigfw/param_store.hpp"

namespace hip {

using ParamStore = rigfw::ParamStore<param_count>;

//! The store of the hip board's description in the flash pages `page_a` and `page_b` (two erase
//! units), at the defaults until loaded.
inline ParamStore make_param_store(uint32_t page_a, uint32_t page_b) { return ParamStore(param_layout, page_a, page_b); }

//! Parameter `p`'s value (every Param is within the store).
inline float param(const ParamStore& store, Param::Index p) { return store.value(p); }

//! The parameters' values in an app configuration (the rest of `c` as it was; the control period
//! is the firmware's own, which control_period_us reports).
template <class S>
void apply_params(const ParamStore& store, Config<S>& c) {
  c.hip_encoder.zero_counts = static_cast<uint32_t>(param(store, Param::hip_zero_counts));
  c.supply_V = S(param(store, Param::supply_V));
  c.hip_pid.kp = S(param(store, Param::kp));
  c.hip_pid.ki = S(param(store, Param::ki));
  c.hip_pid.kd = S(param(store, Param::kd));
  c.hip_pid.derivative_filter_s = S(param(store, Param::kd_filter_s));
  c.hip_pid.output_min = -c.supply_V;
  c.hip_pid.output_max = c.supply_V;
  c.hip_rate_max_rad_s = S(param(store, Param::hip_rate_max));
  c.hip_limit_rad = S(param(store, Param::hip_limit));
  c.wheel_pid.kp = S(param(store, Param::wheel_kp));
  c.wheel_pid.ki = S(param(store, Param::wheel_ki));
  c.wheel_pid.output_min = -c.supply_V;
  c.wheel_pid.output_max = c.supply_V;
  c.wheel_feedforward_V_s = S(param(store, Param::wheel_feedforward));
  c.wheel_counts_per_turn = S(param(store, Param::wheel_counts_per_turn));
  c.reference_timeout_us = static_cast<uint32_t>(param(store, Param::reference_timeout_ms)) * 1000u;
}

} // namespace hip
