// The Airsat board's gains, read through control's rig.gains/1 reader and checked for the board.
#include "rig/sim/gains.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include <fmt/format.h>

#include "rig/control/design.hpp"
#include "rig/io/json.hpp"

namespace rig::sim {

namespace {

// a names array must be exactly `want`
void names(const io::Document& doc, const char* key, const std::vector<std::string>& want) {
  const io::Node v = doc.root().at(key);
  if (v.is_array() && std::all_of(v.json().begin(), v.json().end(), [](const io::Json& n) { return n.is_string(); }) &&
      v.strings() == want)
    return;
  std::string expected = "[";
  for (const auto& w : want) expected += fmt::format("{}\"{}\"", expected.size() > 1 ? ", " : "", w);
  expected += "]";
  fail_data(fmt::format("/{} is {}: the airsat board expects {}", key, doc.json[key].dump(), expected), Where{doc.name});
}

} // namespace

rigfw::LqiGains<double> read_gains(const io::Document& doc, double control_period_s) {
  // the board's names first: a gains file for another plant is told so, not that its K is misshapen
  io::require_schema(doc, "rig.gains/1");
  names(doc, "states", {"x", "y", "theta", "vx", "vy", "omega"});
  names(doc, "inputs", {"Fx", "Fy", "tau"});
  names(doc, "integrated", {"x", "y", "theta"});
  const control::Gains gains = control::read_gains(doc);
  // a discrete design is only right at the rate it was made for
  if (gains.dt_s && std::abs(*gains.dt_s - control_period_s) > 1e-9 * control_period_s)
    fail_data(fmt::format("/dt is {} s: the gains are discrete for that period but the board runs every {} s", *gains.dt_s,
                          control_period_s),
              Where{doc.name});
  // gains files of older versions carry the solver's residue where the plant gives exact zeros
  const Eigen::MatrixXd ks = control::without_negligible(gains.K_state);
  const Eigen::MatrixXd ki = control::without_negligible(gains.K_integral);
  rigfw::LqiGains<double> g;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 6; ++c) g.K_state[r][c] = ks(r, c);
    for (int c = 0; c < 3; ++c) g.K_integral[r][c] = ki(r, c);
  }
  return g;
}

rigfw::LqiGains<double> load_gains(const std::string& path, double control_period_s) {
  return read_gains(io::load_json(path), control_period_s);
}

} // namespace rig::sim
