// Bartels-Stewart on the complex Schur form A = U T U^H: the equation becomes triangular in
// the unknown Y~ = U^H Y U and is solved entry by entry, then Y = real(U Y~ U^H).
// The complex Schur form keeps the substitution free of the 2x2 blocks of the real form.
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "rig/control/lyapunov.hpp"

namespace rig::control {

namespace {
using Cplx = std::complex<double>;
using MatC = Eigen::MatrixXcd;

// a divisor is too small when it is below eps times the size of T
bool tiny(Cplx d, double scale) { return std::abs(d) <= 8.0 * std::numeric_limits<double>::epsilon() * scale; }
} // namespace

bool solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, Eigen::MatrixXd& Y) {
  const Eigen::Index n = A.rows();
  Eigen::ComplexSchur<MatC> schur(A.cast<Cplx>());
  if (schur.info() != Eigen::Success) return false;
  const MatC& T = schur.matrixT();
  const MatC& U = schur.matrixU();
  const MatC Ct = U.adjoint() * C.cast<Cplx>() * U;
  const double scale = std::max(T.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
  // T^H Y + Y T = Ct, entry (i, j) needs rows < i and columns < j already solved
  MatC Yt = MatC::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      Cplx s = Ct(i, j);
      for (Eigen::Index k = 0; k < i; ++k) s -= std::conj(T(k, i)) * Yt(k, j);
      for (Eigen::Index k = 0; k < j; ++k) s -= Yt(i, k) * T(k, j);
      const Cplx d = std::conj(T(i, i)) + T(j, j);
      if (tiny(d, scale)) return false;
      Yt(i, j) = s / d;
    }
  }
  Y = (U * Yt * U.adjoint()).real();
  return true;
}

bool solve_stein(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, Eigen::MatrixXd& Y) {
  const Eigen::Index n = A.rows();
  Eigen::ComplexSchur<MatC> schur(A.cast<Cplx>());
  if (schur.info() != Eigen::Success) return false;
  const MatC& T = schur.matrixT();
  const MatC& U = schur.matrixU();
  const MatC Ct = U.adjoint() * C.cast<Cplx>() * U;
  // T^H Y T - Y = Ct, row by row; M = Y T holds the finished rows
  MatC Yt = MatC::Zero(n, n);
  MatC M = MatC::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      Cplx s = Ct(i, j);
      for (Eigen::Index k = 0; k < i; ++k) s -= std::conj(T(k, i)) * M(k, j);
      Cplx row = 0.0;
      for (Eigen::Index l = 0; l < j; ++l) row += Yt(i, l) * T(l, j);
      s -= std::conj(T(i, i)) * row;
      const Cplx d = std::conj(T(i, i)) * T(j, j) - 1.0;
      if (tiny(d, 1.0)) return false;
      Yt(i, j) = s / d;
    }
    M.row(i) = Yt.row(i) * T;
  }
  Y = (U * Yt * U.adjoint()).real();
  return true;
}

} // namespace rig::control
