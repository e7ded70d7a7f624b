#pragma once
// A run's scenario (JSON "rig.scenario/1"): initial state, sensing, surface, thruster errors,
// and timed disturbances and commands.
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "rig/io/json.hpp"
#include "rig/sim/airsat_plant.hpp"
#include "rig/sim/valve.hpp"

namespace rig::sim {

//! Where the board's estimates come from.
enum class PositionSensing { ideal, imu, tracker };
enum class AttitudeSensing { ideal, imu, tracker };

//! One timed event; a force or torque acts over [t_s, t_s + duration_s).
struct ScenarioEvent {
  enum class Kind { force, torque, random_force, valve_fault, command } kind = Kind::force;
  double t_s = 0;
  double duration_s = std::numeric_limits<double>::infinity();
  double fx_N = 0, fy_N = 0, torque_Nm = 0; //!< force: world frame
  double sigma_N = 0, sigma_Nm = 0;         //!< random force: resampled each control period
  int valve = 0;                            //!< valve fault: 0..3 = +x, -x, +y, -y
  ValveFault fault = ValveFault::none;
  std::string line;                         //!< command: a serial line ("start", "stop", "reset")
};

struct Scenario {
  std::string name = "default";
  AirsatState initial;       //!< pose, twist and wheel speed at t = 0 (gas: full tank)
  PositionSensing position = PositionSensing::ideal;
  AttitudeSensing attitude = AttitudeSensing::ideal;
  bool cutoff = false;       //!< chapter 7's forced motor shutdown
  bool actuation = true;     //!< false: the board never starts (free body)
  bool driver_min_speed = true; //!< the DEC 50/5's minimum-speed behaviour (chapter 7); false: an ideal driver as in the thesis's model
  double start_s = 0;        //!< when the "start" line is sent
  double hold_s = 0;         //!< simulated time after the reference ends
  double gyro_bias_rad_s = 0, accel_bias_m_s2 = 0; //!< added to the model's
  Surface surface;
  ThrusterErrors thrusters;
  std::vector<ScenarioEvent> events;
};

//! Reads a scenario file (rig::io::find_data looks in share/rig/scenarios); unknown keys,
//! bad values and unknown names are data errors naming their JSON path. A former name of a
//! shipped scenario (rotation-ideal-driver, now chapter4-model) reads the current one.
Scenario load_scenario(const std::string& name_or_path);
//! Parses a scenario document's text (for tests).
Scenario parse_scenario(const std::string& text, const std::string& name);
//! Reads a scenario document already loaded (sim-run applies its --set overrides first).
Scenario parse_scenario(const io::Document& doc);
//! The file load_scenario reads for a name or path (a former name finds the current file).
std::filesystem::path find_scenario(const std::string& name_or_path);

} // namespace rig::sim
