// Reading share/rig/airsat.json (rig.airsat-model/1): every section's keys checked, every value
// named by its JSON path in errors.
#include "rig/sim/airsat_model.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "rig/control/plant.hpp"
#include "rig/io/data.hpp"
#include "rig/io/json.hpp"

namespace rig::sim {

AirsatModel load_airsat_model(const std::string& name_or_path) {
  const io::Document doc = io::load_json(io::find_data(name_or_path, io::DataKind::model).string());
  (void)io::accept_schema(doc, {"rig.airsat-model/1", "rig.model/1"});
  const io::Node root = doc.root();
  control::check_airsat_model_sections(root); // every section's keys
  const double inf = HUGE_VAL;
  AirsatModel m;
  // the body is the plant's too (control::read_airsat_body)
  const control::AirsatBody body = control::read_airsat_body(root.at("body"));
  m.mass_kg = body.mass_kg;
  m.inertia_kgm2 = body.inertia_kgm2;
  const io::Node thruster = root.at("thruster");
  const io::Node valve = root.at("valve");
  const io::Node gas = root.at("gas");
  const io::Node feet = root.at("feet");
  const io::Node wheel = root.at("wheel");
  const io::Node motor = root.at("motor");
  const io::Node driver = root.at("driver");
  const io::Node board = root.at("board");
  const io::Node envelope = root.at("envelope");
  const io::Node imu = root.at("imu");
  const io::Node tracker = root.at("tracker");
  m.throat_diameter_m = thruster.at("throat_diameter_m").in_range(1e-6, 1);
  m.nozzles_per_valve = thruster.at("nozzles_per_valve").in_range(0, 16);
  m.gas_temperature_K = thruster.at("gas_temperature_K").in_range(1, 2000);
  m.gamma = thruster.at("gamma").in_range(1.0001, 3);
  m.gas_constant = thruster.at("gas_constant_J_per_kgK").in_range(1, 1e5);
  m.ambient_pressure_Pa = thruster.at("ambient_pressure_Pa").in_range(0, 1e7);
  m.pwm_period_s = valve.at("pwm_period_s").in_range(1e-5, 10);
  m.valve_min_duty = valve.at("min_duty").in_range(0, 1);
  m.valve_max_duty = valve.at("max_duty").in_range(m.valve_min_duty, 1);
  m.valve_filter_tau_s = valve.at("filter_time_constant_s").in_range(0, 100);
  m.pwm_counts = valve.at("pwm_counts").in_range(1, 1e9);
  m.tank_volume_m3 = gas.at("tank_volume_m3").in_range(1e-9, 10);
  m.tank_pressure_Pa = gas.at("tank_pressure_Pa").in_range(0, 1e9);
  m.thruster_regulator_Pa = gas.at("thruster_regulator_Pa").in_range(0, 1e8);
  m.bearing_regulator_Pa = gas.at("bearing_regulator_Pa").in_range(0, 1e8);
  const double bearings = gas.at("bearings").in_range(1, 100);
  m.bearings = bearings;
  m.bearing_load_N = gas.at("bearing_load_N").in_range(1e-9, inf);
  m.bearing_reference_gauge_Pa = gas.at("bearing_reference_gauge_Pa").in_range(1, 1e8);
  m.foot_friction = feet.at("friction_coefficient").in_range(0, 10);
  m.foot_radius_m = feet.at("radius_m").in_range(0, 10);
  const double flow_l_min = gas.at("bearing_flow_l_per_min_anr").in_range(0, 1e4);
  const double rho_anr = gas.at("anr_density_kg_per_m3").in_range(0, 100);
  // l/min ANR to kg/s
  m.bearing_flow_kg_s = bearings * flow_l_min * 1e-3 / 60.0 * rho_anr;
  m.disk_inertia_kgm2 = wheel.at("disk_inertia_kgm2").in_range(1e-12, inf);
  m.kc_Nm_per_A = motor.at("torque_constant_Nm_per_A").in_range(1e-9, inf);
  m.ke_V_per_rad_s = motor.at("voltage_constant_V_per_rad_s").in_range(1e-9, inf);
  m.resistance_ohm = motor.at("resistance_ohm").in_range(1e-9, inf);
  m.inductance_H = motor.at("inductance_H").in_range(1e-12, inf);
  m.rotor_inertia_kgm2 = motor.at("rotor_inertia_kgm2").in_range(0, inf);
  m.friction_Nm_per_rad_s = motor.at("friction_Nm_per_rad_s").in_range(0, inf);
  m.nominal_torque_Nm = motor.at("nominal_torque_Nm").in_range(0, inf);
  m.supply_V = motor.at("supply_V").in_range(0, 1e4);
  m.driver_input_full_scale_V = driver.at("input_full_scale_V").in_range(1e-6, 1e3);
  m.driver_speed_full_scale_rad_s = driver.at("speed_full_scale_rad_s").in_range(1e-6, inf);
  m.driver_min_command_V = driver.at("min_command_V").in_range(0, m.driver_input_full_scale_V);
  m.driver_min_speed_rad_s = driver.at("min_speed_rad_s").in_range(0, m.driver_speed_full_scale_rad_s);
  m.driver_speed_gain_V_per_rad_s = driver.at("speed_gain_V_per_rad_s").in_range(0, inf);
  m.driver_current_limit_A = driver.at("current_limit_A").in_range(1e-9, inf);
  m.driver_min_speed_keeps_direction = driver.at("min_speed_keeps_direction").boolean();
  m.control_period_s = board.at("control_period_s").in_range(1e-5, 10);
  m.countdown_s = board.at("countdown_s").in_range(0, 3600);
  m.wheel_accel_max_rad_s2 = board.at("wheel_accel_max_rad_s2").in_range(0, inf);
  m.motor_duty_max = board.at("duty_max").in_range(0, 1);
  m.cutoff_torque_Nm = board.at("cutoff_torque_Nm").in_range(0, inf);
  m.cutoff_omega_error_rad_s = board.at("cutoff_omega_error_rad_s").in_range(0, inf);
  m.mahony_kp = board.at("mahony_kp").in_range(0, 1e4);
  m.mahony_ki = board.at("mahony_ki").in_range(0, 1e4);
  m.wheel_integrates_ramped = board.at("wheel_integrates_ramped_speed").boolean();
  m.gyro_noise_density = imu.at("gyro_noise_rad_s_per_sqrt_Hz").in_range(0, 10);
  m.gyro_bias_rad_s = imu.at("gyro_bias_rad_s").in_range(-10, 10);
  m.accel_noise_density = imu.at("accel_noise_m_s2_per_sqrt_Hz").in_range(0, 100);
  m.accel_bias_m_s2 = imu.at("accel_bias_m_s2").in_range(-100, 100);
  m.gravity_m_s2 = imu.at("gravity_m_s2").in_range(0, 100);
  m.envelope_position_error_m = envelope.at("position_error_m").in_range(1e-9, 1e6);
  m.envelope_speed_m_s = envelope.at("speed_m_s").in_range(1e-9, 1e6);
  m.envelope_omega_rad_s = envelope.at("omega_rad_s").in_range(1e-9, 1e6);
  m.envelope_wheel_speed_rad_s = envelope.at("wheel_speed_rad_s").in_range(1e-9, 1e9);
  m.tracker_position_noise_m = tracker.at("position_noise_m").in_range(0, 10);
  m.tracker_heading_noise_rad = tracker.at("heading_noise_rad").in_range(0, 10);
  m.tracker_velocity_noise_m_s = tracker.at("velocity_noise_m_s").in_range(0, 10);
  m.tracker_omega_noise_rad_s = tracker.at("omega_noise_rad_s").in_range(0, 10);
  m.tracker_latency_s = tracker.at("latency_s").in_range(0, 10);
  return m;
}

} // namespace rig::sim
