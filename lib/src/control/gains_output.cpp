// The gains as a C header for the boards (the rig.gains/1 document is gains_file.cpp's). Both
// write the gain matrices through without_negligible(), so a decoupled plant's exact zeros print as 0.
#include <cmath>
#include <complex>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "rig/control/design.hpp"
#include "rig/io/c_header.hpp"

namespace rig::control {

namespace {

// the default header name: the plant's name in capitals, other characters as '_'
std::string default_name(const std::string& plant) {
  std::string p;
  for (char c : plant) {
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    p += alnum ? static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c) : '_';
  }
  if (p.empty() || (p.front() >= '0' && p.front() <= '9')) p = "PLANT_" + p;
  return p;
}

// a matrix's entries in row-major order
std::vector<double> row_major(const Eigen::MatrixXd& M) {
  std::vector<double> v;
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j) v.push_back(M(i, j));
  return v;
}

} // namespace

Eigen::MatrixXd without_negligible(const Eigen::MatrixXd& K) {
  Eigen::MatrixXd out = K;
  const double largest = K.size() > 0 ? K.cwiseAbs().maxCoeff() : 0.0;
  if (!std::isfinite(largest)) return out; // nothing is negligible beside an overflow (refused by the caller)
  for (Eigen::Index i = 0; i < out.size(); ++i)
    if (std::abs(out(i)) < negligible_gain * largest) out(i) = 0.0;
  return out;
}

std::string gains_header(const Gains& g, const HeaderOptions& o) {
  io::CHeader h(o.name.empty() ? default_name(g.plant) : o.name, "gains", io::parse_c_scalar(o.scalar), o.precision, "--prefix");
  h.comment(fmt::format("{}: {} gains of the plant {} ({})", o.generator, g.method, g.plant,
                        g.dt_s ? fmt::format("dt = {} s", *g.dt_s) : std::string("continuous time")));
  h.comment("u = -K_STATE (x - x_ref) - K_INTEGRAL z, dz/dt = y_ref - y");
  h.comment(fmt::format("states: {}; inputs: {}; integrated: {}; integral_scale = {}", fmt::join(g.states, ", "),
                        fmt::join(g.inputs, ", "),
                        g.integrated.empty() ? std::string("none") : fmt::format("{}", fmt::join(g.integrated, ", ")),
                        g.integral_scale));
  if (g.board_loop_poles.size() > 0) {
    // the loop the board runs when it reads some states as backward differences
    std::vector<std::string> rates, poles;
    for (const BoardRate& r : g.board_rates) rates.push_back(fmt::format("{} by the backward difference of {}", r.state, r.of));
    for (const std::complex<double>& z : g.board_loop_poles) poles.push_back(fmt::format("{:.6g}{:+.6g}i", z.real(), z.imag()));
    h.comment(fmt::format("the board's loop ({}) has the poles {}", fmt::join(rates, ", "), fmt::join(poles, ", ")));
  }
  const std::string states = h.count("STATES", g.K_state.cols());
  const std::string inputs = h.count("INPUTS", g.K_state.rows());
  const std::string integrated = h.count("INTEGRATED", g.K_integral.cols());
  h.scalar("DT_S", g.dt_s.value_or(0.0));
  const Eigen::MatrixXd K_state = without_negligible(g.K_state), K_integral = without_negligible(g.K_integral);
  const auto rows = static_cast<std::size_t>(K_state.rows());
  h.matrix("K_STATE", row_major(K_state), rows, static_cast<std::size_t>(K_state.cols()), inputs, states);
  if (K_integral.cols() > 0)
    h.matrix("K_INTEGRAL", row_major(K_integral), rows, static_cast<std::size_t>(K_integral.cols()), inputs, integrated);
  return h.finish();
}

} // namespace rig::control
