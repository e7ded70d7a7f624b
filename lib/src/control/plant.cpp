// Named plants and plants given as matrices.
#include <fmt/format.h>

#include "rig/control/plant.hpp"
#include "rig/io/data.hpp"

namespace rig::control {

namespace {

using io::Document;
using io::Json;

std::vector<std::string> names(const Document& doc, const Json& obj, const char* key, Eigen::Index count, const char* prefix,
                               const std::string& path) {
  std::vector<std::string> out;
  const auto it = obj.find(key);
  if (it == obj.end()) {
    for (Eigen::Index i = 0; i < count; ++i) out.push_back(fmt::format("{}{}", prefix, i));
    return out;
  }
  if (!it->is_array() || static_cast<Eigen::Index>(it->size()) != count)
    fail_data(fmt::format("{}/{}: expected an array of {} names", path, key, count), Where{doc.name});
  for (const auto& v : *it) {
    if (!v.is_string()) fail_data(fmt::format("{}/{}: expected names (strings)", path, key), Where{doc.name});
    out.push_back(v.get<std::string>());
  }
  return out;
}

double positive(const Document& doc, const Json& obj, const char* key, const std::string& path) {
  const double v = io::number(doc, io::member(doc, obj, key, path), path + "/" + key);
  if (!(v > 0)) fail_data(fmt::format("{}/{} is {}: expected a positive number", path, key, v), Where{doc.name});
  return v;
}

double non_negative(const Document& doc, const Json& obj, const char* key, const std::string& path) {
  const double v = io::number(doc, io::member(doc, obj, key, path), path + "/" + key);
  if (v < 0) fail_data(fmt::format("{}/{} is {}: expected a number >= 0", path, key, v), Where{doc.name});
  return v;
}

// a plant written as matrices: A, B, optional C (default: all states), D ignored
StateSpace matrices(const Document& doc, const Json& obj, const std::string& path) {
  StateSpace s;
  s.A = io::matrix(doc, io::member(doc, obj, "A", path), path + "/A");
  if (s.A.rows() != s.A.cols())
    fail_data(fmt::format("{}/A is {} x {}: expected a square matrix", path, s.A.rows(), s.A.cols()), Where{doc.name});
  const auto n = static_cast<int>(s.A.rows());
  s.B = io::matrix(doc, io::member(doc, obj, "B", path), path + "/B");
  if (s.B.rows() != n)
    fail_data(fmt::format("{}/B is {} x {}: expected {} rows (the rows of A)", path, s.B.rows(), s.B.cols(), n), Where{doc.name});
  s.C = obj.contains("C") ? io::matrix(doc, obj["C"], path + "/C", -1, n) : Eigen::MatrixXd::Identity(n, n);
  s.D = Eigen::MatrixXd::Zero(s.C.rows(), s.B.cols());
  s.states = names(doc, obj, "states", n, "x", path);
  s.inputs = names(doc, obj, "inputs", s.B.cols(), "u", path);
  s.outputs = obj.contains("C") ? names(doc, obj, "outputs", s.C.rows(), "y", path) : s.states;
  return s;
}

Plant from_model(const Document& doc) {
  const Json& j = doc.json;
  if (!j.is_object()) fail_data("expected a plant model (a JSON object)", Where{doc.name});
  const std::string schema = j.value("schema", std::string());
  const std::string name = j.value("name", std::string());
  Plant p;
  p.name = name.empty() ? "plant" : name;
  if (j.contains("limits")) p.limits = j["limits"];
  if (schema == "rig.model/1" && name == "airsat") {
    const Json& body = io::member(doc, j, "body", "");
    p.model = airsat_model(positive(doc, body, "mass_kg", "/body"), positive(doc, body, "inertia_kgm2", "/body"));
  } else if (schema == "rig.model/1" && name == "joint") {
    const Json& motor = io::member(doc, j, "motor", "");
    const Json& joint = io::member(doc, j, "joint", "");
    p.model = joint_model({positive(doc, motor, "R_ohm", "/motor"), positive(doc, motor, "k_Nm_per_sqrtW", "/motor"),
                           non_negative(doc, motor, "Bv_Nms", "/motor"), positive(doc, joint, "K_Nm_per_rad", "/joint"),
                           non_negative(doc, joint, "B_Nms_per_rad", "/joint"), positive(doc, joint, "J_kgm2", "/joint")});
  } else if (schema == "rig.lti/1" || j.contains("A")) {
    p.model = matrices(doc, j, "");
  } else {
    fail_data(fmt::format("not a plant: expected a rig.model/1 named airsat or joint, or A, B, C matrices (schema {}, name {})",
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

Plant plant_from_json(const Document& doc, const Json& value, const std::string& path) {
  if (value.is_string()) return load_plant(value.get<std::string>());
  if (!value.is_object())
    fail_data(fmt::format("{}: expected a plant name (\"airsat\") or an object with A, B, C", path), Where{doc.name});
  Plant p;
  p.name = value.value("name", std::string("plant"));
  p.model = matrices(doc, value, path);
  return p;
}

} // namespace rig::control
