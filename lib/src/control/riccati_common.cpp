// What CARE and DARE share: checking the problem, removing the cross term, the residuals,
// sorted eigenvalues.
#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "rig/control/riccati.hpp"
#include "reduced.hpp"
#include "residual.hpp"

namespace rig::control {

namespace {

void require_finite(const Eigen::MatrixXd& M, const char* name, const Where& where) {
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j)
      if (!std::isfinite(M(i, j)))
        fail_data(fmt::format("{}[{}][{}] is {}: expected a finite number", name, i, j, M(i, j)), where);
}

void require_shape(const Eigen::MatrixXd& M, const char* name, Eigen::Index rows, Eigen::Index cols, const char* why,
                   const Where& where) {
  if (M.rows() != rows || M.cols() != cols)
    fail_data(fmt::format("{} is {} x {}: expected {} x {} ({})", name, M.rows(), M.cols(), rows, cols, why), where);
}

void require_symmetric(const Eigen::MatrixXd& M, const char* name, const Where& where) {
  const double scale = std::max(M.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = i + 1; j < M.cols(); ++j)
      if (std::abs(M(i, j) - M(j, i)) > 1e-12 * scale)
        fail_data(fmt::format("{} is not symmetric: {}[{}][{}] = {} but {}[{}][{}] = {}", name, name, i, j, M(i, j), name, j,
                              i, M(j, i)),
                  where);
}

} // namespace

void validate(RiccatiProblem& p, const Where& where) {
  if (p.A.rows() == 0) fail_data("A is empty: expected a square matrix with at least one row", where);
  if (p.A.rows() != p.A.cols()) fail_data(fmt::format("A is {} x {}: expected a square matrix", p.A.rows(), p.A.cols()), where);
  const Eigen::Index n = p.A.rows();
  if (p.B.rows() != n || p.B.cols() == 0)
    fail_data(fmt::format("B is {} x {}: expected {} rows (the rows of A) and at least one column", p.B.rows(), p.B.cols(), n),
              where);
  const Eigen::Index m = p.B.cols();
  require_shape(p.Q, "Q", n, n, "the size of A", where);
  require_shape(p.R, "R", m, m, "the columns of B", where);
  if (p.N.size() == 0) p.N = Eigen::MatrixXd::Zero(n, m);
  require_shape(p.N, "N", n, m, "the size of B", where);
  require_finite(p.A, "A", where);
  require_finite(p.B, "B", where);
  require_finite(p.Q, "Q", where);
  require_finite(p.R, "R", where);
  require_finite(p.N, "N", where);
  require_symmetric(p.Q, "Q", where);
  require_symmetric(p.R, "R", where);
  // make the tiny asymmetry exact, then test R > 0 by its smallest eigenvalue
  p.Q = 0.5 * (p.Q + p.Q.transpose()).eval();
  p.R = 0.5 * (p.R + p.R.transpose()).eval();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(p.R, Eigen::EigenvaluesOnly);
  const double lmin = eig.eigenvalues()(0), lmax = eig.eigenvalues()(m - 1);
  if (!(lmin > 1e-14 * std::max(std::abs(lmax), std::numeric_limits<double>::min())) || !(lmin > 0))
    fail_data(fmt::format("R is not positive definite: its smallest eigenvalue is {} (largest {}); expected R > 0", lmin, lmax),
              where);
}

Eigen::MatrixXd care_residual(const RiccatiProblem& p, const Eigen::MatrixXd& X) {
  return detail::care_residual_ext(p, X).matrix;
}

Eigen::MatrixXd dare_residual(const RiccatiProblem& p, const Eigen::MatrixXd& X) {
  return detail::dare_residual_ext(p, X).matrix;
}

namespace detail {

Reduced remove_cross_term(const RiccatiProblem& p) {
  const Eigen::LLT<Eigen::MatrixXd> llt(p.R);
  const Eigen::MatrixXd LiBt = llt.matrixL().solve(p.B.transpose());
  const Eigen::MatrixXd LiNt = llt.matrixL().solve(p.N.transpose());
  Reduced r{p.A - LiBt.transpose() * LiNt, p.Q - LiNt.transpose() * LiNt, LiBt.transpose() * LiBt};
  r.Q = 0.5 * (r.Q + r.Q.transpose()).eval();
  return r;
}

} // namespace detail

Eigen::VectorXcd sorted_eigenvalues(const Eigen::MatrixXd& M) {
  Eigen::VectorXcd e = Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues();
  std::sort(e.data(), e.data() + e.size(), [](std::complex<double> a, std::complex<double> b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return e;
}

} // namespace rig::control
