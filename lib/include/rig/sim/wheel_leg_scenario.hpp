#pragma once
// A wheel-leg run's scenario (JSON "rig.wheel-leg-scenario/1", share/rig/scenarios/): timed
// events as Airsat's scenarios have them: a push on the body, an outside torque on a joint's link
// (which can stretch its spring past the limit), a reed end switch closing, a change of posture.
#include <limits>
#include <string>
#include <vector>

#include "rig/io/json.hpp"

namespace rig::sim {

struct WheelLegEvent {
  enum class Kind { push, joint_load, end_switch, posture } kind = Kind::push;
  double t_s = 0;
  double duration_s = std::numeric_limits<double>::infinity(); //!< push and joint_load act over [t, t + duration)
  double fx_N = 0, fy_N = 0, torque_Nm = 0; //!< push: world frame; joint_load: torque_Nm on the link
  int leg = 0, joint = 0;                   //!< joint_load, end_switch: which (joint 1 or 2)
  bool high = false;                        //!< end_switch: the switch at the positive end
  double height_m = 0;                      //!< posture: the body height the main board then holds
};

struct WheelLegScenario {
  std::string name = "default";
  std::vector<WheelLegEvent> events;
};

//! Reads a scenario by name in share/rig/scenarios or by path; unknown keys and bad values are
//! data errors at their line:col naming their JSON path.
WheelLegScenario load_wheel_leg_scenario(const std::string& name_or_path);
//! Reads a scenario document already loaded (sim-run applies its --set overrides first).
WheelLegScenario parse_wheel_leg_scenario(const io::Document& doc);

} // namespace rig::sim
