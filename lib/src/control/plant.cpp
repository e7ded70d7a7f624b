// Named plants and plants given as matrices.
#include <fmt/format.h>

#include "rig/control/plant.hpp"
#include "rig/io/data.hpp"
#include "rig/io/json.hpp"

namespace rig::control {

namespace {

using io::Document;
using io::Node;

// names of states, inputs or outputs: the member `key`, or prefix0, prefix1, ...
std::vector<std::string> names(const Node& obj, const char* key, Eigen::Index count, const char* prefix) {
  if (const auto v = obj.find(key)) return v->strings(static_cast<int>(count));
  std::vector<std::string> out;
  for (Eigen::Index i = 0; i < count; ++i) out.push_back(fmt::format("{}{}", prefix, i));
  return out;
}

} // namespace

LtiModel read_lti(const Node& obj) {
  obj.keys({"name", "A", "B", "C", "D", "states", "inputs", "outputs", "dt", "discretization", "generator"});
  LtiModel lti;
  StateSpace& s = lti.model;
  const Node A = obj.at("A");
  s.A = A.matrix();
  if (s.A.rows() != s.A.cols())
    fail_data(fmt::format("{} is {} x {}: expected a square matrix", A.path(), s.A.rows(), s.A.cols()), Where{A.document().name});
  const auto n = static_cast<int>(s.A.rows());
  const Node B = obj.at("B");
  s.B = B.matrix();
  if (s.B.rows() != n)
    fail_data(fmt::format("{} is {} x {}: expected {} rows (the rows of A)", B.path(), s.B.rows(), s.B.cols(), n), Where{B.document().name});
  const auto C = obj.find("C");
  s.C = C ? C->matrix(-1, n) : Eigen::MatrixXd::Identity(n, n);
  const auto D = obj.find("D");
  s.D = D ? D->matrix(static_cast<int>(s.C.rows()), static_cast<int>(s.B.cols())) : Eigen::MatrixXd::Zero(s.C.rows(), s.B.cols());
  s.states = names(obj, "states", n, "x");
  s.inputs = names(obj, "inputs", s.B.cols(), "u");
  s.outputs = C ? names(obj, "outputs", s.C.rows(), "y") : s.states;
  if (const auto dt = obj.find("dt"); dt && !dt->is_null()) lti.dt_s = dt->positive();
  if (const auto z = obj.find("discretization")) (void)z->string();
  if (const auto g = obj.find("generator")) (void)g->string();
  return lti;
}

namespace {

// a continuous plant given as matrices (a rig.lti/1 without dt)
StateSpace matrices(const Node& obj) {
  LtiModel lti = read_lti(obj);
  if (lti.dt_s) obj.at("dt").refuse("expected a continuous plant (no dt); a discrete design takes the design's dt");
  return std::move(lti.model);
}

Plant from_model(const Document& doc) {
  if (!doc.json.is_object()) fail_data("expected a plant model (a JSON object)", Where{doc.name});
  const Node root = doc.root();
  const std::string schema = root.optional<std::string>("schema", "");
  const std::string name = root.optional<std::string>("name", "");
  Plant p;
  p.name = name.empty() ? "plant" : name;
  // the former rig.model/1 is unambiguous by its name
  if (schema == "rig.airsat-model/1" || (schema == "rig.model/1" && name == "airsat")) {
    // the plant is the body; the other sections are the simulator's (sim::load_airsat_model)
    check_airsat_model_sections(root);
    const AirsatBody body = read_airsat_body(root.at("body"));
    p.model = airsat_model(body.mass_kg, body.inertia_kgm2);
  } else if (schema == "rig.joint-model/1" || (schema == "rig.model/1" && name == "joint")) {
    root.keys({"name", "motor", "joint"});
    const Node motor = root.at("motor");
    const Node joint = root.at("joint");
    motor.keys({"R_ohm", "k_Nm_per_sqrtW", "Tq_Nm", "Bv_Nms"});
    joint.keys({"K_Nm_per_rad", "B_Nms_per_rad", "J_kgm2"});
    p.model = joint_model({motor.at("R_ohm").positive(), motor.at("k_Nm_per_sqrtW").positive(), motor.at("Bv_Nms").non_negative(),
                           joint.at("K_Nm_per_rad").positive(), joint.at("B_Nms_per_rad").non_negative(),
                           joint.at("J_kgm2").positive()});
  } else if (schema == "rig.lti/1" || (schema.empty() && root.has("A"))) {
    p.model = matrices(root);
  } else {
    fail_data(fmt::format("not a plant: expected a rig.airsat-model/1, a rig.joint-model/1 or a rig.lti/1 with A, B, C "
                          "matrices (schema {}, name {})",
                          schema.empty() ? "none" : schema, name.empty() ? "none" : name),
              Where{doc.name});
  }
  return p;
}

} // namespace

// Appendix A lines 231-245: Au, Bu, Cu = [I 0]
StateSpace airsat_model(double mass_kg, double inertia_kgm2) {
  StateSpace s;
  s.A = Eigen::MatrixXd::Zero(6, 6);
  s.A.topRightCorner(3, 3).setIdentity();
  s.B = Eigen::MatrixXd::Zero(6, 3);
  s.B(3, 0) = 1.0 / mass_kg;
  s.B(4, 1) = 1.0 / mass_kg;
  s.B(5, 2) = 1.0 / inertia_kgm2;
  s.C = Eigen::MatrixXd::Zero(3, 6);
  s.C.leftCols(3).setIdentity();
  s.D = Eigen::MatrixXd::Zero(3, 3);
  s.states = {"x", "y", "theta", "vx", "vy", "omega"};
  s.inputs = {"Fx", "Fy", "tau"};
  s.outputs = {"x", "y", "theta"};
  return s;
}

// Paper 001, section 2.4: motor u = R i + k w_m (eq. 1) with torque k i, viscous friction Bv,
// no rotor inertia (none is given, so the motor side is quasi-static); the joint is a spring K
// and damper B between the motor side angle theta_m and the link angle theta_j of inertia J.
//   k (u - k w_m) / R = Bv w_m + K (theta_m - theta_j) + B (w_m - w_j)   -> w_m
//   J dw_j/dt = K (theta_m - theta_j) + B (w_m - w_j)
// The static friction T_q of Table 3 is a nonlinearity and not part of this linear model.
StateSpace joint_model(const JointParameters& p) {
  const double D = p.k_Nm_per_sqrtW * p.k_Nm_per_sqrtW / p.R_ohm + p.Bv_Nms + p.B_Nms_per_rad;
  const double cu = p.k_Nm_per_sqrtW / p.R_ohm / D; // w_m = cu u - cK (theta_m - theta_j) + cB w_j
  const double cK = p.K_Nm_per_rad / D;
  const double cB = p.B_Nms_per_rad / D;
  StateSpace s;
  // states theta_j, omega_j, theta_m
  s.A = Eigen::MatrixXd::Zero(3, 3);
  s.B = Eigen::MatrixXd::Zero(3, 1);
  s.A(0, 1) = 1.0;
  const double K = p.K_Nm_per_rad, B = p.B_Nms_per_rad, J = p.J_kgm2;
  // J dw_j = K (th_m - th_j) + B (w_m - w_j), w_m substituted
  s.A(1, 0) = (-K + B * cK) / J;
  s.A(1, 1) = (B * cB - B) / J;
  s.A(1, 2) = (K - B * cK) / J;
  s.B(1, 0) = B * cu / J;
  s.A(2, 0) = cK;
  s.A(2, 1) = cB;
  s.A(2, 2) = -cK;
  s.B(2, 0) = cu;
  s.C = Eigen::MatrixXd::Zero(1, 3);
  s.C(0, 0) = 1.0;
  s.D = Eigen::MatrixXd::Zero(1, 1);
  s.states = {"theta_j", "omega_j", "theta_m"};
  s.inputs = {"u_V"};
  s.outputs = {"theta_j"};
  return s;
}

Plant load_plant(const std::string& name_or_path) {
  const auto path = io::find_data(name_or_path, io::DataKind::model);
  return from_model(io::load_json(path.string()));
}

void check_airsat_model_sections(const Node& root) {
  root.keys({"name", "body", "limits", "thruster", "valve", "gas", "feet", "wheel", "motor", "driver", "board", "envelope", "imu", "tracker"});
  // each section's keys (the body's are read_airsat_body's; the limits are for people and for
  // Bryson's rule in airsat-lqi.json)
  const auto section = [&](std::string_view name, std::initializer_list<std::string_view> keys) {
    if (root.has(name)) root.at(name).keys(keys);
  };
  section("limits", {"force_max_N", "torque_max_Nm"});
  section("thruster", {"throat_diameter_m", "nozzles_per_valve", "gas_temperature_K", "gamma", "gas_constant_J_per_kgK", "ambient_pressure_Pa"});
  section("valve", {"pwm_period_s", "min_duty", "max_duty", "filter_time_constant_s", "pwm_counts"});
  section("gas", {"tank_volume_m3", "tank_pressure_Pa", "thruster_regulator_Pa", "bearing_regulator_Pa", "bearings", "bearing_flow_l_per_min_anr", "bearing_load_N", "bearing_reference_gauge_Pa", "anr_density_kg_per_m3"});
  section("feet", {"friction_coefficient", "radius_m"});
  section("wheel", {"disk_diameter_m", "disk_thickness_m", "density_kg_per_m3", "disk_inertia_kgm2"});
  section("motor", {"torque_constant_Nm_per_A", "voltage_constant_V_per_rad_s", "resistance_ohm", "inductance_H", "rotor_inertia_kgm2", "friction_Nm_per_rad_s", "nominal_torque_Nm", "supply_V"});
  section("driver", {"input_full_scale_V", "speed_full_scale_rad_s", "min_command_V", "min_speed_rad_s", "speed_gain_V_per_rad_s", "current_limit_A", "min_speed_keeps_direction"});
  section("board", {"control_period_s", "countdown_s", "wheel_accel_max_rad_s2", "duty_max", "cutoff_torque_Nm", "cutoff_omega_error_rad_s", "mahony_kp", "mahony_ki", "wheel_integrates_ramped_speed"});
  section("envelope", {"position_error_m", "speed_m_s", "omega_rad_s", "wheel_speed_rad_s"});
  section("imu", {"gyro_noise_rad_s_per_sqrt_Hz", "gyro_bias_rad_s", "accel_noise_m_s2_per_sqrt_Hz", "accel_bias_m_s2", "gravity_m_s2"});
  section("tracker", {"position_noise_m", "heading_noise_rad", "velocity_noise_m_s", "omega_noise_rad_s", "latency_s"});
}

AirsatBody read_airsat_body(const Node& body) {
  body.keys({"mass_kg", "inertia_kgm2", "frame_x_m", "frame_y_m"});
  return {body.at("mass_kg").positive(), body.at("inertia_kgm2").positive()};
}

Plant plant_from_json(const Node& value) {
  if (value.is_string()) return load_plant(value.string());
  if (!value.is_object()) value.fail("expected a plant name (\"airsat\") or an object with A, B, C");
  Plant p;
  p.name = value.optional<std::string>("name", "plant");
  p.model = matrices(value);
  return p;
}

} // namespace rig::control
