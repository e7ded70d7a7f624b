// Reading share/rig/airsat.json: every value named by its JSON path in errors.
#include "rig/sim/airsat_model.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "rig/io/data.hpp"
#include "rig/io/json.hpp"

namespace rig::sim {

namespace {

struct Reader {
  const io::Document& doc;
  double get(const char* section, const char* key, double lo, double hi) const {
    const std::string path = fmt::format("/{}", section);
    const auto& obj = io::member(doc, doc.json, section, "");
    const auto& v = io::member(doc, obj, key, path);
    const std::string vpath = fmt::format("/{}/{}", section, key);
    const double x = io::number(doc, v, vpath);
    if (!(x >= lo && x <= hi)) fail_data(fmt::format("{} is {}: expected a value in [{}, {}]", vpath, x, lo, hi), Where{doc.name});
    return x;
  }
  bool flag(const char* section, const char* key) const {
    const auto& obj = io::member(doc, doc.json, section, "");
    const auto& v = io::member(doc, obj, key, fmt::format("/{}", section));
    if (!v.is_boolean()) fail_data(fmt::format("/{}/{}: expected true or false", section, key), Where{doc.name});
    return v.get<bool>();
  }
};

} // namespace

AirsatModel load_airsat_model(const std::string& name_or_path) {
  const io::Document doc = io::load_json(io::find_data(name_or_path, io::DataKind::model).string());
  io::require_schema(doc, "rig.model/1");
  const Reader r{doc};
  const double inf = HUGE_VAL;
  AirsatModel m;
  m.mass_kg = r.get("body", "mass_kg", 1e-6, inf);
  m.inertia_kgm2 = r.get("body", "inertia_kgm2", 1e-9, inf);
  m.throat_diameter_m = r.get("thruster", "throat_diameter_m", 1e-6, 1);
  m.nozzles_per_valve = r.get("thruster", "nozzles_per_valve", 0, 16);
  m.gas_temperature_K = r.get("thruster", "gas_temperature_K", 1, 2000);
  m.gamma = r.get("thruster", "gamma", 1.0001, 3);
  m.gas_constant = r.get("thruster", "gas_constant_J_per_kgK", 1, 1e5);
  m.ambient_pressure_Pa = r.get("thruster", "ambient_pressure_Pa", 0, 1e7);
  m.pwm_period_s = r.get("valve", "pwm_period_s", 1e-5, 10);
  m.valve_min_duty = r.get("valve", "min_duty", 0, 1);
  m.valve_max_duty = r.get("valve", "max_duty", m.valve_min_duty, 1);
  m.valve_filter_tau_s = r.get("valve", "filter_time_constant_s", 0, 100);
  m.pwm_counts = r.get("valve", "pwm_counts", 1, 1e9);
  m.tank_volume_m3 = r.get("gas", "tank_volume_m3", 1e-9, 10);
  m.tank_pressure_Pa = r.get("gas", "tank_pressure_Pa", 0, 1e9);
  m.thruster_regulator_Pa = r.get("gas", "thruster_regulator_Pa", 0, 1e8);
  m.bearing_regulator_Pa = r.get("gas", "bearing_regulator_Pa", 0, 1e8);
  const double bearings = r.get("gas", "bearings", 1, 100);
  m.bearings = bearings;
  m.bearing_load_N = r.get("gas", "bearing_load_N", 1e-9, inf);
  m.bearing_reference_gauge_Pa = r.get("gas", "bearing_reference_gauge_Pa", 1, 1e8);
  m.foot_friction = r.get("feet", "friction_coefficient", 0, 10);
  m.foot_radius_m = r.get("feet", "radius_m", 0, 10);
  const double flow_l_min = r.get("gas", "bearing_flow_l_per_min_anr", 0, 1e4);
  const double rho_anr = r.get("gas", "anr_density_kg_per_m3", 0, 100);
  // l/min ANR to kg/s
  m.bearing_flow_kg_s = bearings * flow_l_min * 1e-3 / 60.0 * rho_anr;
  m.disk_inertia_kgm2 = r.get("wheel", "disk_inertia_kgm2", 1e-12, inf);
  m.kc_Nm_per_A = r.get("motor", "torque_constant_Nm_per_A", 1e-9, inf);
  m.ke_V_per_rad_s = r.get("motor", "voltage_constant_V_per_rad_s", 1e-9, inf);
  m.resistance_ohm = r.get("motor", "resistance_ohm", 1e-9, inf);
  m.inductance_H = r.get("motor", "inductance_H", 1e-12, inf);
  m.rotor_inertia_kgm2 = r.get("motor", "rotor_inertia_kgm2", 0, inf);
  m.friction_Nm_per_rad_s = r.get("motor", "friction_Nm_per_rad_s", 0, inf);
  m.nominal_torque_Nm = r.get("motor", "nominal_torque_Nm", 0, inf);
  m.supply_V = r.get("motor", "supply_V", 0, 1e4);
  m.driver_input_full_scale_V = r.get("driver", "input_full_scale_V", 1e-6, 1e3);
  m.driver_speed_full_scale_rad_s = r.get("driver", "speed_full_scale_rad_s", 1e-6, inf);
  m.driver_min_command_V = r.get("driver", "min_command_V", 0, m.driver_input_full_scale_V);
  m.driver_min_speed_rad_s = r.get("driver", "min_speed_rad_s", 0, m.driver_speed_full_scale_rad_s);
  m.driver_speed_gain_V_per_rad_s = r.get("driver", "speed_gain_V_per_rad_s", 0, inf);
  m.driver_current_limit_A = r.get("driver", "current_limit_A", 1e-9, inf);
  m.driver_min_speed_keeps_direction = r.flag("driver", "min_speed_keeps_direction");
  m.control_period_s = r.get("board", "control_period_s", 1e-5, 10);
  m.countdown_s = r.get("board", "countdown_s", 0, 3600);
  m.wheel_accel_max_rad_s2 = r.get("board", "wheel_accel_max_rad_s2", 0, inf);
  m.motor_duty_max = r.get("board", "duty_max", 0, 1);
  m.cutoff_torque_Nm = r.get("board", "cutoff_torque_Nm", 0, inf);
  m.cutoff_omega_error_rad_s = r.get("board", "cutoff_omega_error_rad_s", 0, inf);
  m.mahony_kp = r.get("board", "mahony_kp", 0, 1e4);
  m.mahony_ki = r.get("board", "mahony_ki", 0, 1e4);
  m.wheel_integrates_ramped = r.flag("board", "wheel_integrates_ramped_speed");
  m.gyro_noise_density = r.get("imu", "gyro_noise_rad_s_per_sqrt_Hz", 0, 10);
  m.gyro_bias_rad_s = r.get("imu", "gyro_bias_rad_s", -10, 10);
  m.accel_noise_density = r.get("imu", "accel_noise_m_s2_per_sqrt_Hz", 0, 100);
  m.accel_bias_m_s2 = r.get("imu", "accel_bias_m_s2", -100, 100);
  m.gravity_m_s2 = r.get("imu", "gravity_m_s2", 0, 100);
  m.envelope_position_error_m = r.get("envelope", "position_error_m", 1e-9, 1e6);
  m.envelope_speed_m_s = r.get("envelope", "speed_m_s", 1e-9, 1e6);
  m.envelope_omega_rad_s = r.get("envelope", "omega_rad_s", 1e-9, 1e6);
  m.envelope_wheel_speed_rad_s = r.get("envelope", "wheel_speed_rad_s", 1e-9, 1e9);
  m.tracker_position_noise_m = r.get("tracker", "position_noise_m", 0, 10);
  m.tracker_heading_noise_rad = r.get("tracker", "heading_noise_rad", 0, 10);
  m.tracker_velocity_noise_m_s = r.get("tracker", "velocity_noise_m_s", 0, 10);
  m.tracker_omega_noise_rad_s = r.get("tracker", "omega_noise_rad_s", 0, 10);
  m.tracker_latency_s = r.get("tracker", "latency_s", 0, 10);
  return m;
}

} // namespace rig::sim
