// The board's loop with rates read as backward differences (board_loop.hpp): the ZOH plant, the
// board's integrator and its law written as one discrete system.
#include "rig/control/board_loop.hpp"

#include <algorithm>

#include "rig/control/zoh.hpp"

namespace rig::control {

Eigen::MatrixXd board_loop_matrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C_integrated,
                                  const Eigen::MatrixXd& K_state, const Eigen::MatrixXd& K_integral, double dt_s,
                                  const std::vector<DifferencedState>& differenced) {
  const Discretized z = c2d_zoh(A, B, dt_s);
  const Eigen::Index n = A.rows(), p = C_integrated.rows(), m = B.cols();
  // the measured states whose last reading the board holds, each once
  std::vector<Eigen::Index> held;
  for (const DifferencedState& d : differenced)
    if (std::find(held.begin(), held.end(), d.of) == held.end()) held.push_back(d.of);
  const auto h = static_cast<Eigen::Index>(held.size());
  const auto slot = [&](Eigen::Index of) { return static_cast<Eigen::Index>(std::find(held.begin(), held.end(), of) - held.begin()); };

  // the law u = -L_x x - K_integral z - L_m m: each differenced state's gain moves onto the
  // measured state (over dt) and onto its held reading (over -dt)
  Eigen::MatrixXd L_x = K_state, L_m = Eigen::MatrixXd::Zero(m, h);
  for (const DifferencedState& d : differenced) {
    L_x.col(d.of) += K_state.col(d.state) / dt_s;
    L_m.col(slot(d.of)) -= K_state.col(d.state) / dt_s;
    L_x.col(d.state).setZero();
  }

  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + p + h, n + p + h);
  // the plant over one period under the held voltage
  M.block(0, 0, n, n) = z.Ad - z.Bd * L_x;
  M.block(0, n, n, p) = -z.Bd * K_integral;
  M.block(0, n + p, n, h) = -z.Bd * L_m;
  // the integrator of the tracking error
  M.block(n, 0, p, n) = -dt_s * C_integrated;
  M.block(n, n, p, p).setIdentity();
  // this period's readings, held for the next difference
  for (Eigen::Index k = 0; k < h; ++k) M(n + p + k, held[static_cast<std::size_t>(k)]) = 1.0;
  return M;
}

} // namespace rig::control
