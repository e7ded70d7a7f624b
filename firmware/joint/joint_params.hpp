#pragma once
// The joint board's parameters (paper section 2.2: its ID, encoder offsets and controller
// parameters, in flash): described in share/rig/joint-params.json, which the build turns into
// joint/param_layout.hpp (cmake/ParamLayout.cmake), kept by a rigfw::ParamStore in two rows of the
// parameter area and read into the app's Config. Layout 2; layout 1 is the fixed record of
// joint/settings.hpp in the area's first row, which a board migrates by name on its first boot
// with this layout (the record stays where it is until the area is erased).
#include <stdint.h>

#include "joint/joint_app.hpp"
#include "joint/param_layout.hpp"
#include "joint/settings.hpp"
#include "rigfw/ota_flash_layout.hpp"
#include "rigfw/ota_self_test.hpp"
#include "rigfw/param_store.hpp"

namespace joint {

using ParamStore = rigfw::ParamStore<param_count>;

//! Where a joint keeps its parameters in its parameter area: the store's two pages, and the
//! layout-1 record an older firmware wrote.
struct ParamPlaces {
  uint32_t page_a;
  uint32_t page_b;
  uint32_t settings_v1;
};

constexpr ParamPlaces param_places(const rigfw::OtaLayout& l) {
  return {l.parameters + l.row_bytes, l.parameters + 2 * l.row_bytes, l.parameters};
}

//! True when the parameter area holds something at `places` that load_params() could not read
//! (rigfw/ota_self_test.hpp: a new image that cannot read its parameters does not confirm itself).
inline bool params_unreadable(righal::Flash& flash, const ParamPlaces& places, rigfw::ParamSource source) {
  const uint32_t where[3] = {places.page_a, places.page_b, places.settings_v1};
  return rigfw::params_unreadable(flash, where, 3, source);
}
static_assert(rigfw::record_bytes<rigfw::ParamImage<param_count>>() <= rigfw::joint_ota_layout.row_bytes,
              "a parameter page is one row of the SAMD21's flash");
static_assert(3 * rigfw::joint_ota_layout.row_bytes <= rigfw::joint_ota_layout.parameters_bytes);

//! The store of the joint's description at `places`, at the defaults until loaded.
inline ParamStore make_param_store(const ParamPlaces& places) { return ParamStore(param_layout, places.page_a, places.page_b); }

//! Loads the newest copy; with none, migrates the layout-1 record by name (a value outside the new
//! limits keeps its default); with neither, the defaults. Save after a migration to keep it.
inline rigfw::ParamSource load_params(ParamStore& store, righal::Flash& flash, const ParamPlaces& places) {
  const rigfw::ParamSource s = store.load(flash);
  if (s != rigfw::ParamSource::defaults) return s;
  Settings old;
  if (load_settings(flash, places.settings_v1, old) != rigfw::RecordStatus::ok) return s;
  (void)store.assign(Param::leg, float(old.leg));
  (void)store.assign(Param::joint, float(old.joint));
  (void)store.assign(Param::link_zero_counts, float(old.link_zero_counts));
  (void)store.assign(Param::motor_zero_counts, float(old.motor_zero_counts));
  (void)store.assign(Param::k_theta_j, old.K_state[0]);
  (void)store.assign(Param::k_omega_j, old.K_state[1]);
  (void)store.assign(Param::k_theta_m, old.K_state[2]);
  (void)store.assign(Param::k_integral, old.K_integral);
  (void)store.assign(Param::spring_extension_max, old.spring_extension_max_rad);
  return rigfw::ParamSource::migrated;
}

//! Parameter `p`'s value (every Param is within the store).
inline float param(const ParamStore& store, Param::Index p) { return store.value(p); }

//! The parameters' values in an app configuration (the rest of `c` as it was; the control period
//! is the firmware's own, which control_period_us reports).
template <class S>
void apply_params(const ParamStore& store, Config<S>& c) {
  c.link_encoder.zero_counts = static_cast<uint32_t>(param(store, Param::link_zero_counts));
  c.motor_encoder.zero_counts = static_cast<uint32_t>(param(store, Param::motor_zero_counts));
  c.gains.K_state[0] = S(param(store, Param::k_theta_j));
  c.gains.K_state[1] = S(param(store, Param::k_omega_j));
  c.gains.K_state[2] = S(param(store, Param::k_theta_m));
  c.gains.K_integral = S(param(store, Param::k_integral));
  c.spring_extension_max_rad = S(param(store, Param::spring_extension_max));
  c.reference_timeout_us = static_cast<uint32_t>(param(store, Param::reference_timeout_ms)) * 1000u;
  c.supply_V = S(param(store, Param::supply_V));
}

} // namespace joint
