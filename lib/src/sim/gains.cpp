#include "rig/sim/gains.hpp"

#include "rig/control/design.hpp"

#include <cmath>
#include <iostream>

#include <fmt/format.h>

namespace rig::sim {

namespace {

// a names array must be exactly `want`
void names(const io::Document& doc, const char* key, std::initializer_list<const char*> want) {
  const auto& v = io::member(doc, doc.json, key, "");
  std::string expected = "[";
  for (const char* w : want) expected += fmt::format("{}\"{}\"", expected.size() > 1 ? ", " : "", w);
  expected += "]";
  bool ok = v.is_array() && v.size() == want.size();
  if (ok) {
    std::size_t i = 0;
    for (const char* w : want) ok = ok && v[i].is_string() && v[i++].get<std::string>() == w;
  }
  if (!ok) fail_data(fmt::format("/{} is {}: the airsat board expects {}", key, v.dump(), expected), Where{doc.name});
}

} // namespace

rigfw::LqiGains<double> read_gains(const io::Document& doc, double control_period_s) {
  io::require_schema(doc, "rig.gains/1");
  names(doc, "states", {"x", "y", "theta", "vx", "vy", "omega"});
  names(doc, "inputs", {"Fx", "Fy", "tau"});
  names(doc, "integrated", {"x", "y", "theta"});
  // a discrete design is only right at the rate it was made for
  if (const auto it = doc.json.find("dt"); it != doc.json.end() && !it->is_null()) {
    const double dt = io::number(doc, *it, "/dt");
    if (std::abs(dt - control_period_s) > 1e-9 * control_period_s)
      fail_data(fmt::format("/dt is {} s: the gains are discrete for that period but the board runs every {} s", dt, control_period_s), Where{doc.name});
  }
  Eigen::MatrixXd ks = io::matrix(doc, io::member(doc, doc.json, "K_state", ""), "/K_state", 3, 6);
  Eigen::MatrixXd ki = io::matrix(doc, io::member(doc, doc.json, "K_integral", ""), "/K_integral", 3, 3);
  // gains files of older versions carry the solver's residue where the plant gives exact zeros
  ks = control::without_negligible(ks);
  ki = control::without_negligible(ki);
  rigfw::LqiGains<double> g;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 6; ++c) g.K_state[r][c] = ks(r, c);
    for (int c = 0; c < 3; ++c) g.K_integral[r][c] = ki(r, c);
  }
  return g;
}

rigfw::LqiGains<double> load_gains(const std::string& path, double control_period_s) {
  // "-": the gains come on standard input (the caller has made sure the reference does not)
  if (path == "-") return read_gains(io::read_json(std::cin, "<stdin>"), control_period_s);
  return read_gains(io::load_json(path), control_period_s);
}

} // namespace rig::sim
