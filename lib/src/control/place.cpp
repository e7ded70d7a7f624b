// Ackermann's formula for a single input: K = e_n' Ctrb^-1 phi(A), phi the desired
// characteristic polynomial, built from real factors (A - p) and (A^2 - 2 Re p A + |p|^2).
#include <cmath>

#include <Eigen/LU>
#include <fmt/format.h>

#include "rig/control/lqr.hpp"
#include "rig/control/lti.hpp"
#include "rig/io/error.hpp"

namespace rig::control {

Eigen::MatrixXd place_ackermann(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b, const Eigen::VectorXcd& poles) {
  const Eigen::Index n = A.rows();
  if (n == 0 || A.cols() != n) fail_data(fmt::format("A is {} x {}: expected a square matrix", A.rows(), A.cols()));
  if (b.rows() != n || b.cols() != 1)
    fail_data(fmt::format("B is {} x {}: pole placement needs a single input, {} x 1", b.rows(), b.cols(), n));
  if (poles.size() != n) fail_data(fmt::format("{} poles given: expected {} (the states)", poles.size(), n));
  if (!controllable(A, b)) fail_operation("cannot place the poles: (A, B) is not controllable");

  // phi(A) from the poles, pairing each complex pole with its conjugate
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd phi = I;
  std::vector<bool> used(static_cast<std::size_t>(n), false);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (used[static_cast<std::size_t>(i)]) continue;
    used[static_cast<std::size_t>(i)] = true;
    const std::complex<double> p = poles(i);
    const double scale = std::max(1.0, std::abs(p));
    if (std::abs(p.imag()) <= 1e-12 * scale) {
      phi = (phi * (A - p.real() * I)).eval();
      continue;
    }
    Eigen::Index mate = -1;
    for (Eigen::Index j = i + 1; j < n && mate < 0; ++j)
      if (!used[static_cast<std::size_t>(j)] && std::abs(poles(j) - std::conj(p)) <= 1e-10 * scale) mate = j;
    if (mate < 0) fail_data(fmt::format("pole {} is {}{:+}i: expected its complex conjugate among the poles", i, p.real(), p.imag()));
    used[static_cast<std::size_t>(mate)] = true;
    phi = (phi * (A * A - 2.0 * p.real() * A + std::norm(p) * I)).eval();
  }

  // w' Ctrb = e_n', K = w' phi(A)
  Eigen::MatrixXd ctrb(n, n);
  ctrb.col(0) = b;
  for (Eigen::Index k = 1; k < n; ++k) ctrb.col(k) = A * ctrb.col(k - 1);
  const Eigen::VectorXd w = ctrb.transpose().partialPivLu().solve(Eigen::VectorXd::Unit(n, n - 1));
  return w.transpose() * phi;
}

} // namespace rig::control
