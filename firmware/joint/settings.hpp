#pragma once
// What a joint board keeps in its flash (paper section 2.2): its place on the robot (joint 1
// of leg 0 is "joint10"), its encoders' offsets and its controller's parameters, so that any board
// can be fitted to any joint and be configured there. Stored as a rigfw record of layout 1; the
// layout is fixed (float, whatever scalar the app runs on).
#include <stdint.h>

#include "joint/joint_app.hpp"
#include "rigfw/stored_record.hpp"

namespace joint {

constexpr uint16_t settings_layout = 1;

struct Settings {
  uint8_t leg = 0;                //!< 0..3
  uint8_t joint = 0;              //!< position on the leg: 0 hip, 1 upper, 2 lower
  uint16_t reserved = 0;
  uint32_t link_zero_counts = 0;  //!< link encoder reading at theta_j = 0
  uint32_t motor_zero_counts = 0; //!< motor-side encoder reading at theta_m = 0
  float K_state[3] = {};
  float K_integral = 0;
  float spring_extension_max_rad = 0.35f;
};

//! The settings' values in an app configuration (the rest of `c` as it was).
template <class S>
void apply_settings(const Settings& s, Config<S>& c) {
  c.link_encoder.zero_counts = s.link_zero_counts;
  c.motor_encoder.zero_counts = s.motor_zero_counts;
  for (int k = 0; k < 3; ++k) c.gains.K_state[k] = S(s.K_state[k]);
  c.gains.K_integral = S(s.K_integral);
  c.spring_extension_max_rad = S(s.spring_extension_max_rad);
}

//! Loads the settings stored at `offset`; `s` is unchanged unless the result is ok.
inline rigfw::RecordStatus load_settings(righal::Flash& flash, uint32_t offset, Settings& s) {
  return rigfw::load_record(flash, offset, settings_layout, s);
}

//! Stores `s` at `offset` (a multiple of the flash's erase unit).
inline righal::FlashResult store_settings(righal::Flash& flash, uint32_t offset, const Settings& s) {
  return rigfw::store_record(flash, offset, settings_layout, s);
}

} // namespace joint
