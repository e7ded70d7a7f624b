// Reading a design document (rig.design/1) and solving it: LQR or LQI, continuous or discrete.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "rig/control/board_loop.hpp"
#include "rig/control/design.hpp"
#include "rig/control/lqr.hpp"
#include "rig/control/zoh.hpp"
#include "rig/io/data.hpp"

namespace rig::control {

namespace {

using io::Document;
using io::Node;

// a weight: an array of rows, or an array of numbers for a diagonal
Eigen::MatrixXd weight(const Node& v, Eigen::Index size) {
  const auto s = static_cast<int>(size);
  if (v.is_array() && v.size() > 0 && v[0].is_number()) {
    const Eigen::VectorXd d = v.vector(s);
    return d.asDiagonal();
  }
  return v.matrix(s, s);
}

// a weight by Bryson's rule from maxima: diag(1 / max^2)
Eigen::MatrixXd bryson_part(const Node& v, Eigen::Index size) {
  const Eigen::VectorXd maxima = v.vector(static_cast<int>(size));
  try {
    return bryson(maxima, Eigen::VectorXd::Ones(1)).Q;
  } catch (const Error& err) {
    fail_data(v.path() + ": " + err.message().substr(err.message().find('[')), Where{v.document().name});
  }
}

// the rows of C for the named outputs (or states) to integrate
Eigen::MatrixXd selection(const Node& integrate, const StateSpace& m, const std::vector<std::string>& names) {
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
      integrate[i].fail(fmt::format("no output or state named \"{}\" (outputs: {})", names[i], known));
    }
  }
  return C;
}

// the states the board reads as backward differences: {"state": "measured state", ...}
std::vector<BoardRate> board_rates(const Node& root, const StateSpace& m) {
  std::vector<BoardRate> out;
  const auto rates = root.find("board_rates");
  if (!rates) return out;
  if (!rates->is_object()) rates->refuse("expected an object naming, for each state the board does not measure, the state it differences");
  const auto is_state = [&](const std::string& s) { return std::find(m.states.begin(), m.states.end(), s) != m.states.end(); };
  for (const auto& [state, of] : rates->members()) {
    if (!is_state(state)) rates->fail(fmt::format("\"{}\" is not a state of the plant (states: {})", state, fmt::join(m.states, ", ")));
    const std::string measured = of.string();
    if (!is_state(measured)) of.refuse(fmt::format("expected a state of the plant ({})", fmt::join(m.states, ", ")));
    if (measured == state || rates->has(measured)) of.refuse("expected a measured state (one that is not itself read as a difference)");
    out.push_back({state, measured});
  }
  return out;
}

// weights, integrated outputs and time domain of a design on a known plant
void read_options(const Document& doc, Design& d) {
  const Node root = doc.root();
  root.keys({"name", "plant", "integrate", "weights", "dt", "discretization", "integral_scale", "board_rates"});
  const StateSpace& m = d.plant.model;
  d.integrated.clear();
  if (const auto integrate = root.find("integrate")) {
    d.integrated = integrate->strings();
    d.C_integrated = selection(*integrate, m, d.integrated);
  } else {
    d.C_integrated = Eigen::MatrixXd(0, m.A.rows());
  }
  const Eigen::Index n = m.A.rows() + static_cast<Eigen::Index>(d.integrated.size());
  const Eigen::Index nu = m.B.cols();
  const Node w = root.at("weights");
  w.keys({"Q", "R", "N", "Q_max", "R_max", "bryson"});
  if (const auto b = w.find("bryson")) {
    b->keys({"max_errors", "max_inputs"});
    const Eigen::VectorXd e = b->at("max_errors").vector(static_cast<int>(n));
    const Eigen::VectorXd u = b->at("max_inputs").vector(static_cast<int>(nu));
    try {
      const Weights bw = bryson(e, u);
      d.Q = bw.Q;
      d.R = bw.R;
    } catch (const Error& err) {
      fail_data(b->path() + "/" + err.message(), Where{doc.name});
    }
  } else {
    const auto Q_max = w.find("Q_max"), R_max = w.find("R_max");
    d.Q = Q_max ? bryson_part(*Q_max, n) : weight(w.at("Q"), n);
    d.R = R_max ? bryson_part(*R_max, nu) : weight(w.at("R"), nu);
  }
  const auto N = w.find("N");
  d.N = N ? N->matrix(static_cast<int>(n), static_cast<int>(nu)) : Eigen::MatrixXd::Zero(n, nu);
  d.dt_s.reset();
  if (const auto dt = root.find("dt"); dt && !dt->is_null()) {
    const double v = dt->number();
    if (!(v > 0)) dt->refuse("expected a positive sample period in seconds, or null");
    d.dt_s = v;
  }
  d.discretization = root.optional<std::string>("discretization", "zoh");
  if (d.discretization != "zoh" && d.discretization != "lqrd") root.at("discretization").refuse("expected \"zoh\" or \"lqrd\"");
  d.integral_scale = root.optional("integral_scale", 1.0);
  if (!(d.integral_scale > 0)) root.at("integral_scale").refuse("expected a number > 0");
  d.board_rates = board_rates(root, m);
  d.source = doc.name;
}

// the design an alias document stands for: {"alias_of": "NAME"}, found in share/rig
Document resolve_alias(const Document& doc) {
  const Node root = doc.root();
  const auto target = root.find("alias_of");
  if (!target) return doc;
  root.keys({"name", "alias_of"});
  const std::string name = target->string();
  Document real = io::load_data(name, io::DataKind::design, "rig.design/1");
  if (real.root().has("alias_of")) target->refuse("expected the name of a design, not of another alias");
  return real;
}

} // namespace

Design read_design(const Document& doc) {
  io::require_schema(doc, "rig.design/1");
  const Document real = resolve_alias(doc);
  Design d;
  d.plant = plant_from_json(real.root().at("plant"));
  read_options(real, d);
  d.source = doc.name; // the name it was asked by, an alias's own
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
  const Document real = resolve_alias(doc);
  Design d;
  d.plant = plant;
  read_options(real, d);
  d.source = doc.name;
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
  // the loop the board runs: its rates by backward differences over its period
  g.board_rates = d.board_rates;
  if (!d.board_rates.empty() && d.dt_s) {
    std::vector<DifferencedState> differenced;
    const auto index = [&](const std::string& s) {
      const auto it = std::find(m.states.begin(), m.states.end(), s);
      if (it == m.states.end())
        fail_data(fmt::format("board_rates names \"{}\", not a state of the plant {} (states: {})", s, d.plant.name, fmt::join(m.states, ", ")), where);
      return static_cast<Eigen::Index>(it - m.states.begin());
    };
    for (const BoardRate& r : d.board_rates) differenced.push_back({index(r.state), index(r.of)});
    g.board_loop_poles = sorted_eigenvalues(board_loop_matrix(m.A, m.B, d.C_integrated, g.K_state, g.K_integral, *d.dt_s, differenced));
  }
  return g;
}

} // namespace rig::control
