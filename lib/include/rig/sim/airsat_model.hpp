#pragma once
// The Airsat plant as data (share/rig/airsat.json): body, thrusters, valves, gas, wheel, motor,
// driver, board constants, IMU and tracker. Read-only during a run.
#include <string>

#include "rig/io/json.hpp"

namespace rig::sim {

struct AirsatModel {
  // body (Appendix A lines 1-6)
  double mass_kg = 0, inertia_kgm2 = 0;
  // thrusters (Table 4.1, Figure 4.6)
  double throat_diameter_m = 0, nozzles_per_valve = 0, gas_temperature_K = 0, gamma = 0, gas_constant = 0, ambient_pressure_Pa = 0;
  // valves (4.2.3, Figure 4.8)
  double pwm_period_s = 0, valve_min_duty = 0, valve_max_duty = 0, valve_filter_tau_s = 0;
  double pwm_counts = 0; //!< steps of the board's PWM timer over a period: a command under half a step is none
  // gas (3.1.5, 3.1.6, Table 3.1)
  double tank_volume_m3 = 0, tank_pressure_Pa = 0, thruster_regulator_Pa = 0, bearing_regulator_Pa = 0;
  double bearing_flow_kg_s = 0; //!< all bearings together
  double bearings = 0, bearing_load_N = 0, bearing_reference_gauge_Pa = 0; //!< load each carries at the reference pressure
  // the bearings' faces on the surface once they have lost their lift
  double foot_friction = 0, foot_radius_m = 0;
  // wheel and motor (Table 3.2, eq. 4.2.2)
  double disk_inertia_kgm2 = 0, rotor_inertia_kgm2 = 0, kc_Nm_per_A = 0, ke_V_per_rad_s = 0, resistance_ohm = 0, inductance_H = 0;
  double friction_Nm_per_rad_s = 0, nominal_torque_Nm = 0, supply_V = 0;
  // DEC 50/5 driver (5.1.3, 7.2.1)
  double driver_input_full_scale_V = 0, driver_speed_full_scale_rad_s = 0, driver_min_command_V = 0, driver_min_speed_rad_s = 0;
  double driver_speed_gain_V_per_rad_s = 0, driver_current_limit_A = 0;
  bool driver_min_speed_keeps_direction = true; //!< at minimum speed the motor keeps the direction it turns (7.2.1)
  // board (5.1.3, 5.2, 7.2.2)
  double control_period_s = 0, countdown_s = 0, wheel_accel_max_rad_s2 = 0, motor_duty_max = 0, cutoff_torque_Nm = 0, cutoff_omega_error_rad_s = 0;
  double mahony_kp = 0, mahony_ki = 0;
  bool wheel_integrates_ramped = true; //!< 5.1.3: the torque integrates from the ramped speed (no separate theoretical speed)
  // IMU (MPU-9250) and external tracker
  double gyro_noise_density = 0, gyro_bias_rad_s = 0, accel_noise_density = 0, accel_bias_m_s2 = 0, gravity_m_s2 = 0;
  // envelope: beyond any of these the run has diverged (sim-run exits 1)
  double envelope_position_error_m = 0, envelope_speed_m_s = 0, envelope_omega_rad_s = 0, envelope_wheel_speed_rad_s = 0;
  double tracker_position_noise_m = 0, tracker_heading_noise_rad = 0, tracker_velocity_noise_m_s = 0, tracker_omega_noise_rad_s = 0, tracker_latency_s = 0;

  //! Disk plus rotor: what the motor turns.
  [[nodiscard]] double wheel_inertia_kgm2() const { return disk_inertia_kgm2 + rotor_inertia_kgm2; }
};

//! Loads a model by name or path (rig::io::find_data); every value is checked for range.
AirsatModel load_airsat_model(const std::string& name_or_path);
//! Reads a model document already loaded (sim-run applies its --set overrides first).
AirsatModel parse_airsat_model(const io::Document& doc);

} // namespace rig::sim
