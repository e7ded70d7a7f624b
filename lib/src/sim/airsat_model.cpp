// Reading share/rig/airsat.json (rig.airsat-model/1): every section's keys checked, every value
// named by its JSON path in errors.
#include "rig/sim/airsat_model.hpp"

#include <cmath>
#include <span>
#include <string>

#include <fmt/format.h>

#include "rig/control/plant.hpp"
#include "rig/io/data.hpp"
#include "rig/io/json.hpp"

namespace rig::sim {

namespace {

//! A number of a section read into a member of the model, refused outside its range [lo, hi]
//! (hi may be infinite: a mass, an inertia, a motor constant has no upper bound).
struct Range {
  double lo, hi;
};
struct Field {
  const char* key;
  double AirsatModel::*member;
  Range range;
};

constexpr double inf = HUGE_VAL;
constexpr Range fraction{0, 1};       // a duty
constexpr Range non_negative{0, inf}; // a friction, a limit that may be zero
constexpr Range regulated{0, 1e8};    // a pressure regulator's setting, Pa
constexpr Range noise{0, 10};         // a sensor noise's standard deviation, in its unit
using M = AirsatModel;
constexpr Field thruster[] = {
    {"throat_diameter_m", &M::throat_diameter_m, {1e-6, 1}},
    {"nozzles_per_valve", &M::nozzles_per_valve, {0, 16}},
    {"gas_temperature_K", &M::gas_temperature_K, {1, 2000}},
    {"gamma", &M::gamma, {1.0001, 3}},
    {"gas_constant_J_per_kgK", &M::gas_constant, {1, 1e5}},
    {"ambient_pressure_Pa", &M::ambient_pressure_Pa, {0, 1e7}},
};
constexpr Field valve[] = {
    {"pwm_period_s", &M::pwm_period_s, {1e-5, 10}},
    {"min_duty", &M::valve_min_duty, fraction},
    {"filter_time_constant_s", &M::valve_filter_tau_s, {0, 100}},
    {"pwm_counts", &M::pwm_counts, {1, 1e9}},
};
constexpr Field gas[] = {
    {"tank_volume_m3", &M::tank_volume_m3, {1e-9, 10}},
    {"tank_pressure_Pa", &M::tank_pressure_Pa, {0, 1e9}},
    {"thruster_regulator_Pa", &M::thruster_regulator_Pa, regulated},
    {"bearing_regulator_Pa", &M::bearing_regulator_Pa, regulated},
    {"bearings", &M::bearings, {1, 100}},
    {"bearing_reference_gauge_Pa", &M::bearing_reference_gauge_Pa, {1, 1e8}},
    {"bearing_load_N", &M::bearing_load_N, {1e-9, inf}},
};
constexpr Field feet[] = {
    {"friction_coefficient", &M::foot_friction, {0, 10}},
    {"radius_m", &M::foot_radius_m, {0, 10}},
};
constexpr Field motor[] = {
    {"supply_V", &M::supply_V, {0, 1e4}},
    {"torque_constant_Nm_per_A", &M::kc_Nm_per_A, {1e-9, inf}},
    {"voltage_constant_V_per_rad_s", &M::ke_V_per_rad_s, {1e-9, inf}},
    {"resistance_ohm", &M::resistance_ohm, {1e-9, inf}},
    {"inductance_H", &M::inductance_H, {1e-12, inf}},
    {"rotor_inertia_kgm2", &M::rotor_inertia_kgm2, non_negative},
    {"friction_Nm_per_rad_s", &M::friction_Nm_per_rad_s, non_negative},
    {"nominal_torque_Nm", &M::nominal_torque_Nm, non_negative},
};
constexpr Field driver[] = {
    {"input_full_scale_V", &M::driver_input_full_scale_V, {1e-6, 1e3}},
    {"speed_full_scale_rad_s", &M::driver_speed_full_scale_rad_s, {1e-6, inf}},
    {"speed_gain_V_per_rad_s", &M::driver_speed_gain_V_per_rad_s, non_negative},
    {"current_limit_A", &M::driver_current_limit_A, {1e-9, inf}},
};
constexpr Field board[] = {
    {"control_period_s", &M::control_period_s, {1e-5, 10}},
    {"countdown_s", &M::countdown_s, {0, 3600}},
    {"duty_max", &M::motor_duty_max, fraction},
    {"mahony_kp", &M::mahony_kp, {0, 1e4}},
    {"mahony_ki", &M::mahony_ki, {0, 1e4}},
    {"wheel_accel_max_rad_s2", &M::wheel_accel_max_rad_s2, non_negative},
    {"cutoff_torque_Nm", &M::cutoff_torque_Nm, non_negative},
    {"cutoff_omega_error_rad_s", &M::cutoff_omega_error_rad_s, non_negative},
};
constexpr Field imu[] = {
    {"gyro_noise_rad_s_per_sqrt_Hz", &M::gyro_noise_density, noise},
    {"gyro_bias_rad_s", &M::gyro_bias_rad_s, {-10, 10}},
    {"accel_noise_m_s2_per_sqrt_Hz", &M::accel_noise_density, {0, 100}},
    {"accel_bias_m_s2", &M::accel_bias_m_s2, {-100, 100}},
    {"gravity_m_s2", &M::gravity_m_s2, {0, 100}},
};
constexpr Field envelope[] = {
    {"position_error_m", &M::envelope_position_error_m, {1e-9, 1e6}},
    {"speed_m_s", &M::envelope_speed_m_s, {1e-9, 1e6}},
    {"omega_rad_s", &M::envelope_omega_rad_s, {1e-9, 1e6}},
    {"wheel_speed_rad_s", &M::envelope_wheel_speed_rad_s, {1e-9, 1e9}},
};
constexpr Field tracker[] = {
    {"position_noise_m", &M::tracker_position_noise_m, noise},
    {"heading_noise_rad", &M::tracker_heading_noise_rad, noise},
    {"velocity_noise_m_s", &M::tracker_velocity_noise_m_s, noise},
    {"omega_noise_rad_s", &M::tracker_omega_noise_rad_s, noise},
    {"latency_s", &M::tracker_latency_s, {0, 10}},
};
constexpr Field wheel[] = {
    {"disk_inertia_kgm2", &M::disk_inertia_kgm2, {1e-12, inf}},
};

//! Every section's plain numbers, by the section's name in the document.
struct Section {
  const char* name;
  std::span<const Field> fields;
};
constexpr Section sections[] = {
    {"thruster", thruster},
    {"valve", valve},
    {"gas", gas},
    {"feet", feet},
    {"motor", motor},
    {"driver", driver},
    {"board", board},
    {"imu", imu},
    {"envelope", envelope},
    {"tracker", tracker},
    {"wheel", wheel},
};

} // namespace

AirsatModel load_airsat_model(const std::string& name_or_path) { return parse_airsat_model(io::load_data(name_or_path, io::DataKind::model)); }

AirsatModel parse_airsat_model(const io::Document& doc) {
  (void)io::accept_schema(doc, {"rig.airsat-model/1", "rig.model/1"});
  const io::Node root = doc.root();
  control::check_airsat_model_sections(root); // every section's keys
  AirsatModel m;
  // the body is the plant's too (control::read_airsat_body)
  const control::AirsatBody body = control::read_airsat_body(root.at("body"));
  m.mass_kg = body.mass_kg;
  m.inertia_kgm2 = body.inertia_kgm2;
  // every plain number: its place in the document, its member and its range
  for (const Section& section : sections) {
    const io::Node node = root.at(section.name);
    for (const Field& f : section.fields) m.*f.member = node.at(f.key).in_range(f.range.lo, f.range.hi);
  }
  // the ranges that depend on another value of the document
  m.valve_max_duty = root.at("valve").at("max_duty").in_range(m.valve_min_duty, 1);
  const io::Node driver = root.at("driver");
  m.driver_min_command_V = driver.at("min_command_V").in_range(0, m.driver_input_full_scale_V);
  m.driver_min_speed_rad_s = driver.at("min_speed_rad_s").in_range(0, m.driver_speed_full_scale_rad_s);
  m.driver_min_speed_keeps_direction = driver.at("min_speed_keeps_direction").boolean();
  m.wheel_integrates_ramped = root.at("board").at("wheel_integrates_ramped_speed").boolean();
  // l/min ANR to kg/s, for all the bearings together
  const io::Node gas = root.at("gas");
  const double flow_l_min = gas.at("bearing_flow_l_per_min_anr").in_range(0, 1e4);
  const double rho_anr = gas.at("anr_density_kg_per_m3").in_range(0, 100);
  m.bearing_flow_kg_s = m.bearings * flow_l_min * 1e-3 / 60.0 * rho_anr;
  return m;
}

} // namespace rig::sim
