// ZOH: integrating dx/dt = A x + B u with u held over [0, dt] gives x(dt) = e^{A dt} x(0) +
// (int_0^dt e^{A s} ds) B u, both read off one exponential of the block matrix [A B; 0 0] dt
// (Van Loan 1978). Eigen's MatrixFunctions evaluates it by Pade scaling and squaring.
#include <cmath>

#include <fmt/format.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "rig/control/zoh.hpp"
#include "rig/io/error.hpp"

namespace rig::control {

Discretized c2d_zoh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt_s) {
  if (A.rows() == 0 || A.rows() != A.cols()) fail_data(fmt::format("A is {} x {}: expected a square matrix", A.rows(), A.cols()));
  const Eigen::Index n = A.rows(), m = B.cols();
  if (B.rows() != n) fail_data(fmt::format("B is {} x {}: expected {} rows (the rows of A)", B.rows(), B.cols(), n));
  if (!A.allFinite() || !B.allFinite()) fail_data("A and B must hold finite numbers only");
  if (!(dt_s > 0) || !std::isfinite(dt_s)) fail_data(fmt::format("dt is {}: expected a positive sample period in seconds", dt_s));
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * dt_s;
  M.topRightCorner(n, m) = B * dt_s;
  // scaling and squaring needs ||M|| / 2^s small with s bounded; beyond that it loses the answer
  if (M.cwiseAbs().colwise().sum().maxCoeff() > 1e100)
    fail_data(fmt::format("dt {} s times the entries of A and B is too large to discretize (||[A B] dt|| > 1e100); "
                          "expected a shorter sample period", dt_s));
  const Eigen::MatrixXd E = M.exp();
  if (!E.allFinite())
    fail_operation(fmt::format("e^(A dt) overflows at dt {} s (the plant grows by more than 1e308 over one period); "
                               "expected a shorter sample period", dt_s));
  return {E.topLeftCorner(n, n), E.topRightCorner(n, m)};
}

} // namespace rig::control
