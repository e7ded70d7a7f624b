// PBH tests: lambda is an uncontrollable eigenvalue of (A, B) iff [A - lambda I, B] loses rank;
// the rank is judged by the smallest singular value, which is robust to the eigenvalue errors
// of defective A (a controllable pair keeps sigma_min away from zero for every lambda).
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <limits>

#include "rig/control/lti.hpp"

namespace rig::control {

std::vector<UncontrollableMode> uncontrollable_modes(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, bool discrete,
                                                     bool all, double tol) {
  const Eigen::Index n = A.rows(), m = B.cols();
  std::vector<UncontrollableMode> out;
  if (n == 0) return out;
  Eigen::MatrixXd AB(n, n + m);
  AB << A, B;
  const double scale = std::max(AB.jacobiSvd().singularValues()(0), std::numeric_limits<double>::min());
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(A, false);
  const Eigen::VectorXcd lambda = eig.eigenvalues();
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::complex<double> l = lambda(k);
    // only modes that need moving, unless asked for all of them
    const double stab_margin = discrete ? std::abs(l) - 1.0 : l.real();
    if (!all && stab_margin < -1e-12 * std::max(1.0, discrete ? 1.0 : scale)) continue;
    Eigen::MatrixXcd M(n, n + m);
    M.leftCols(n) = A.cast<std::complex<double>>() - l * Eigen::MatrixXcd::Identity(n, n);
    M.rightCols(m) = B.cast<std::complex<double>>();
    const Eigen::VectorXd s = M.jacobiSvd().singularValues();
    const double smin = s(s.size() - 1);
    if (smin <= tol * scale) out.push_back({l, smin / scale});
  }
  return out;
}

bool controllable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double tol) {
  return uncontrollable_modes(A, B, false, true, tol).empty();
}

bool stabilizable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, bool discrete, double tol) {
  return uncontrollable_modes(A, B, discrete, false, tol).empty();
}

bool detectable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, bool discrete, double tol) {
  return stabilizable(A.transpose(), C.transpose(), discrete, tol);
}

} // namespace rig::control
