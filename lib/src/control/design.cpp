// Reading a design document (rig.design/1) and solving it: LQR or LQI, continuous or discrete.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "rig/control/design.hpp"
#include "rig/control/lqr.hpp"
#include "rig/control/zoh.hpp"
#include "rig/io/data.hpp"

namespace rig::control {

namespace {

using io::Document;
using io::Json;

// a weight: an array of rows, or an array of numbers for a diagonal
Eigen::MatrixXd weight(const Document& doc, const Json& v, const std::string& path, Eigen::Index size) {
  const auto s = static_cast<int>(size);
  if (v.is_array() && !v.empty() && v[0].is_number()) {
    const Eigen::VectorXd d = io::vector(doc, v, path, s);
    return d.asDiagonal();
  }
  return io::matrix(doc, v, path, s, s);
}

// a weight by Bryson's rule from maxima: diag(1 / max^2)
Eigen::MatrixXd bryson_part(const Document& doc, const Json& v, const std::string& path, Eigen::Index size) {
  const Eigen::VectorXd maxima = io::vector(doc, v, path, static_cast<int>(size));
  try {
    return bryson(maxima, Eigen::VectorXd::Ones(1)).Q;
  } catch (const Error& err) {
    fail_data(path + ": " + err.message().substr(err.message().find('[')), Where{doc.name});
  }
}

// the rows of C for the named outputs (or states) to integrate
Eigen::MatrixXd selection(const Document& doc, const StateSpace& m, const std::vector<std::string>& names) {
  const Eigen::Index n = m.A.rows();
  Eigen::MatrixXd C(static_cast<Eigen::Index>(names.size()), n);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    if (auto it = std::find(m.outputs.begin(), m.outputs.end(), names[i]); it != m.outputs.end()) {
      C.row(r) = m.C.row(it - m.outputs.begin());
    } else if (auto st = std::find(m.states.begin(), m.states.end(), names[i]); st != m.states.end()) {
      C.row(r) = Eigen::RowVectorXd::Unit(n, st - m.states.begin());
    } else {
      std::string known;
      for (const auto& o : m.outputs) known += (known.empty() ? "" : ", ") + o;
      fail_data(fmt::format("/integrate/{}: no output or state named \"{}\" (outputs: {})", i, names[i], known), Where{doc.name});
    }
  }
  return C;
}

// weights, integrated outputs and time domain of a design on a known plant
void read_options(const Document& doc, Design& d) {
  const Json& j = doc.json;
  const StateSpace& m = d.plant.model;
  d.integrated.clear();
  if (j.contains("integrate")) {
    if (!j["integrate"].is_array()) fail_data("/integrate: expected an array of output names", Where{doc.name});
    for (const auto& v : j["integrate"]) {
      if (!v.is_string()) fail_data("/integrate: expected output names (strings)", Where{doc.name});
      d.integrated.push_back(v.get<std::string>());
    }
  }
  d.C_integrated = selection(doc, m, d.integrated);
  const Eigen::Index n = m.A.rows() + static_cast<Eigen::Index>(d.integrated.size());
  const Eigen::Index nu = m.B.cols();
  const Json& w = io::member(doc, j, "weights", "");
  if (w.contains("bryson")) {
    const Json& b = w["bryson"];
    const Eigen::VectorXd e = io::vector(doc, io::member(doc, b, "max_errors", "/weights/bryson"), "/weights/bryson/max_errors",
                                         static_cast<int>(n));
    const Eigen::VectorXd u = io::vector(doc, io::member(doc, b, "max_inputs", "/weights/bryson"), "/weights/bryson/max_inputs",
                                         static_cast<int>(nu));
    try {
      const Weights bw = bryson(e, u);
      d.Q = bw.Q;
      d.R = bw.R;
    } catch (const Error& err) {
      fail_data("/weights/bryson/" + err.message(), Where{doc.name});
    }
  } else {
    d.Q = w.contains("Q_max") ? bryson_part(doc, w["Q_max"], "/weights/Q_max", n)
                              : weight(doc, io::member(doc, w, "Q", "/weights"), "/weights/Q", n);
    d.R = w.contains("R_max") ? bryson_part(doc, w["R_max"], "/weights/R_max", nu)
                              : weight(doc, io::member(doc, w, "R", "/weights"), "/weights/R", nu);
  }
  d.N = w.contains("N") ? io::matrix(doc, w["N"], "/weights/N", static_cast<int>(n), static_cast<int>(nu))
                        : Eigen::MatrixXd::Zero(n, nu);
  d.dt_s.reset();
  if (j.contains("dt") && !j["dt"].is_null()) {
    const double dt = io::number(doc, j["dt"], "/dt");
    if (!(dt > 0)) fail_data(fmt::format("/dt is {}: expected a positive sample period in seconds, or null", dt), Where{doc.name});
    d.dt_s = dt;
  }
  d.discretization = j.value("discretization", std::string("zoh"));
  if (d.discretization != "zoh" && d.discretization != "lqrd")
    fail_data(fmt::format("/discretization is \"{}\": expected \"zoh\" or \"lqrd\"", d.discretization), Where{doc.name});
  d.integral_scale = j.contains("integral_scale") ? io::number(doc, j["integral_scale"], "/integral_scale") : 1.0;
  if (!(d.integral_scale > 0))
    fail_data(fmt::format("/integral_scale is {}: expected a number > 0", d.integral_scale), Where{doc.name});
  d.source = doc.name;
}

} // namespace

Design read_design(const Document& doc) {
  io::require_schema(doc, "rig.design/1");
  Design d;
  d.plant = plant_from_json(doc, io::member(doc, doc.json, "plant", ""), "/plant");
  read_options(doc, d);
  return d;
}

Design default_design(const Plant& plant) {
  std::filesystem::path path;
  try {
    path = io::find_data(plant.name + "-lqi", io::DataKind::design);
  } catch (const Error&) {
    fail_usage(fmt::format("no default design for the plant \"{}\" (no {}-lqi.json in share/rig): give a design document",
                           plant.name, plant.name));
  }
  Document doc = io::load_json(path.string());
  doc.name = plant.name + "-lqi";
  io::require_schema(doc, "rig.design/1");
  Design d;
  d.plant = plant;
  read_options(doc, d);
  return d;
}

Gains design_gains(const Design& d) {
  const StateSpace& m = d.plant.model;
  const Eigen::Index n = m.A.rows(), p = d.C_integrated.rows();
  Gains g;
  g.plant = d.plant.name;
  g.dt_s = d.dt_s;
  g.states = m.states;
  g.inputs = m.inputs;
  g.integrated = d.integrated;
  g.integral_scale = d.integral_scale;
  const bool lqi = p > 0;
  const std::string kind = lqi ? "lqi" : "lqr";
  const Where where{d.source};
  require_semidefinite_cost(d.Q, d.R, d.N, where);
  // the problem solved, kept in the gains: the (augmented) pair and the weights
  const auto solve = [&](const Augmented& plant, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, const Eigen::MatrixXd& N,
                         bool discrete, const std::string& method) {
    g.A = plant.A;
    g.B = plant.B;
    g.Q = Q;
    g.R = R;
    g.N = N;
    const RiccatiProblem problem{g.A, g.B, g.Q, g.R, g.N};
    g.solution = discrete ? dare(problem, where) : care(problem, where);
    g.method = kind + method;
  };
  if (!d.dt_s) {
    solve(lqi ? integral_augment(m.A, m.B, d.C_integrated) : Augmented{m.A, m.B}, d.Q, d.R, d.N, false, "-continuous");
  } else if (d.discretization == "zoh") {
    // ZOH of the plant, the integrator z[k+1] = z[k] + dt (r - y[k]), weights as given
    const Augmented aug = lqi ? integral_augment(m.A, m.B, d.C_integrated, *d.dt_s) : [&] {
      const Discretized z = c2d_zoh(m.A, m.B, *d.dt_s);
      return Augmented{z.Ad, z.Bd};
    }();
    solve(aug, d.Q, d.R, d.N, true, "-discrete-zoh");
  } else {
    // lqrd: the continuous (augmented) plant and cost, both sampled by ZOH (Van Loan)
    const Augmented aug = lqi ? integral_augment(m.A, m.B, d.C_integrated) : Augmented{m.A, m.B};
    const DiscreteCost c = discretize_cost(aug.A, aug.B, d.Q, d.R, d.N, *d.dt_s);
    solve(Augmented{c.Ad, c.Bd}, c.Qd, c.Rd, c.Nd, true, "-lqrd");
  }
  g.K_state = g.solution.K.leftCols(n);
  g.K_integral = d.integral_scale * g.solution.K.rightCols(p);
  return g;
}

} // namespace rig::control
