// The rig.gains/1 document: written by lqi-gains, read by sim-run, both here so the two cannot
// drift apart. The gain matrices are written through without_negligible().
#include <fmt/format.h>

#include "rig/control/design.hpp"
#include "rig/io/json.hpp"

namespace rig::control {

namespace {

// poles as [re, im] pairs
Eigen::VectorXcd complex_vector(const io::Node& poles) {
  const std::vector<io::Node> items = poles.items(-1, "poles [re, im]");
  Eigen::VectorXcd v(static_cast<Eigen::Index>(items.size()));
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Eigen::VectorXd z = items[i].vector(2);
    v(static_cast<Eigen::Index>(i)) = {z(0), z(1)};
  }
  return v;
}

} // namespace

io::OrderedJson gains_json(const Gains& g, const std::string& generator) {
  io::OrderedJson j;
  j["schema"] = "rig.gains/1";
  j["plant"] = g.plant;
  j["method"] = g.method;
  j["solver"] = g.solution.method;
  j["dt"] = g.dt_s ? io::OrderedJson(*g.dt_s) : io::OrderedJson(nullptr);
  j["states"] = g.states;
  j["inputs"] = g.inputs;
  j["integrated"] = g.integrated;
  j["K"] = io::rows_json(without_negligible(g.solution.K));
  j["K_state"] = io::rows_json(without_negligible(g.K_state));
  j["K_integral"] = io::rows_json(without_negligible(g.K_integral));
  j["integral_scale"] = g.integral_scale;
  j["X"] = io::rows_json(g.solution.X);
  j["poles"] = io::complex_json(g.solution.poles);
  // the loop the board runs, where it reads some states as backward differences
  if (g.board_loop_poles.size() > 0) {
    io::OrderedJson rates = io::OrderedJson::object();
    for (const BoardRate& r : g.board_rates) rates[r.state] = r.of;
    j["board_rates"] = rates;
    j["board_loop_poles"] = io::complex_json(g.board_loop_poles);
  }
  j["residual"] = g.solution.residual;
  j["iterations"] = g.solution.iterations;
  j["refinements"] = g.solution.refinements;
  j["A"] = io::rows_json(g.A);
  j["B"] = io::rows_json(g.B);
  j["Q"] = io::rows_json(g.Q);
  j["R"] = io::rows_json(g.R);
  j["generator"] = generator;
  return j;
}

Gains read_gains(const io::Document& doc) {
  io::require_schema(doc, "rig.gains/1");
  const io::Node root = doc.root();
  root.keys({"plant", "method", "solver", "dt", "states", "inputs", "integrated", "K", "K_state", "K_integral", "integral_scale",
             "X", "poles", "board_rates", "board_loop_poles", "residual", "iterations", "refinements", "A", "B", "Q", "R", "generator", "design"});
  Gains g;
  g.plant = root.optional<std::string>("plant", "");
  g.method = root.optional<std::string>("method", "");
  g.solution.method = root.optional<std::string>("solver", "");
  if (const auto dt = root.find("dt"); dt && !dt->is_null()) g.dt_s = dt->number();
  g.states = root.at("states").strings();
  g.inputs = root.at("inputs").strings();
  g.integrated = root.at("integrated").strings();
  const auto n = static_cast<int>(g.states.size()), m = static_cast<int>(g.inputs.size());
  const auto p = static_cast<int>(g.integrated.size());
  g.K_state = root.at("K_state").matrix(m, n);
  g.K_integral = p == 0 ? Eigen::MatrixXd(m, 0) : root.at("K_integral").matrix(m, p);
  g.integral_scale = root.optional("integral_scale", 1.0);
  // the solve's record, where the file keeps it (files of other tools may hold only the gains)
  g.solution.K = root.has("K") ? root.at("K").matrix(m, n + p) : Eigen::MatrixXd(m, 0);
  if (const auto X = root.find("X")) g.solution.X = X->matrix(n + p, n + p);
  if (const auto poles = root.find("poles")) g.solution.poles = complex_vector(*poles);
  if (const auto rates = root.find("board_rates"))
    for (const auto& [state, of] : rates->members()) g.board_rates.push_back({state, of.string()});
  if (const auto poles = root.find("board_loop_poles")) g.board_loop_poles = complex_vector(*poles);
  g.solution.residual = root.optional("residual", 0.0);
  g.solution.iterations = root.optional("iterations", 0);
  g.solution.refinements = root.optional("refinements", 0);
  if (const auto A = root.find("A")) g.A = A->matrix(n + p, n + p);
  if (const auto B = root.find("B")) g.B = B->matrix(n + p, m);
  if (const auto Q = root.find("Q")) g.Q = Q->matrix(n + p, n + p);
  if (const auto R = root.find("R")) g.R = R->matrix(m, m);
  for (const char* key : {"generator", "design"})
    if (const auto v = root.find(key); v && !v->is_null()) (void)v->string();
  return g;
}

Gains load_gains(const std::string& path) { return read_gains(io::load_json(path)); }

} // namespace rig::control
