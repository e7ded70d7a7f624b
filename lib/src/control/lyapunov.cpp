// Bartels-Stewart on the real Schur form A = U T U' (T quasi-upper-triangular: 1x1 blocks for
// real eigenvalues, 2x2 for complex pairs): the equation becomes block-triangular in
// Y~ = U' Y U and is solved block by block, each block a Sylvester equation of size at most 2x2
// (a 4x4 linear system by Kronecker products), then Y = U Y~ U'.
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "rig/control/lyapunov.hpp"

namespace rig::control {

namespace {

// blocks of at most 2 x 2 and their Kronecker systems of at most 4 x 4, on the stack
using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4>;
using Blk = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 2, 2>;

// start and size of each diagonal block of a quasi-triangular T
std::vector<std::pair<Eigen::Index, Eigen::Index>> blocks(const Eigen::MatrixXd& T) {
  std::vector<std::pair<Eigen::Index, Eigen::Index>> out;
  const Eigen::Index n = T.rows();
  for (Eigen::Index i = 0; i < n;) {
    const Eigen::Index s = (i + 1 < n && T(i + 1, i) != 0.0) ? 2 : 1;
    out.emplace_back(i, s);
    i += s;
  }
  return out;
}

// solves K vec(Y) = vec(R) for a p x q block; false if K is numerically singular
bool solve_small(const Small& K, const Blk& R, Eigen::Index p, Eigen::Index q, double scale, Blk& Y) {
  const double tol = 8.0 * std::numeric_limits<double>::epsilon() * scale;
  if (p * q == 1) {
    // 1 x 1: a scalar division (most blocks)
    if (std::abs(K(0, 0)) <= tol) return false;
    Y.resize(1, 1);
    Y(0, 0) = R(0, 0) / K(0, 0);
    return true;
  }
  Small rhs(p * q, 1);
  for (Eigen::Index j = 0; j < q; ++j)
    for (Eigen::Index i = 0; i < p; ++i) rhs(j * p + i, 0) = R(i, j);
  const Eigen::FullPivLU<Small> lu(K);
  if (std::abs(lu.matrixLU()(p * q - 1, p * q - 1)) <= tol) return false;
  const Small y = lu.solve(rhs);
  Y.resize(p, q);
  for (Eigen::Index j = 0; j < q; ++j)
    for (Eigen::Index i = 0; i < p; ++i) Y(i, j) = y(j * p + i, 0);
  return true;
}

// the Kronecker matrix of a' Y + Y b (stein = false) or a' Y b - Y (stein = true), vec by columns
Small kron(const Blk& a, const Blk& b, bool stein) {
  const Eigen::Index p = a.rows(), q = b.rows();
  Small K = Small::Zero(p * q, p * q);
  for (Eigen::Index j = 0; j < q; ++j)
    for (Eigen::Index l = 0; l < q; ++l)
      for (Eigen::Index i = 0; i < p; ++i)
        for (Eigen::Index k = 0; k < p; ++k) {
          double v = 0.0;
          if (stein) {
            v = a(k, i) * b(l, j); // (b' kron a')(j p + i, l p + k)
            if (i == k && j == l) v -= 1.0;
          } else {
            if (j == l) v += a(k, i);
            if (i == k) v += b(l, j);
          }
          K(j * p + i, l * p + k) = v;
        }
  return K;
}

} // namespace

SchurSolver::SchurSolver(const Eigen::MatrixXd& A) {
  Eigen::RealSchur<Eigen::MatrixXd> schur(A);
  ok_ = schur.info() == Eigen::Success;
  if (ok_) {
    T_ = schur.matrixT();
    U_ = schur.matrixU();
  }
}

Eigen::VectorXcd SchurSolver::eigenvalues() const {
  const Eigen::Index n = T_.rows();
  Eigen::VectorXcd e(n);
  for (const auto& [i, s] : blocks(T_)) {
    if (s == 1) {
      e(i) = T_(i, i);
      continue;
    }
    // the complex pair of a 2x2 block [a b; c d]
    const double a = T_(i, i), b = T_(i, i + 1), c = T_(i + 1, i), d = T_(i + 1, i + 1);
    const double mean = 0.5 * (a + d), disc = 0.25 * (a - d) * (a - d) + b * c;
    const double im = std::sqrt(std::max(-disc, 0.0));
    e(i) = {mean, -im};
    e(i + 1) = {mean, im};
  }
  return e;
}

bool SchurSolver::lyapunov(const Eigen::MatrixXd& C, Eigen::MatrixXd& Y) const {
  const Eigen::Index n = T_.rows();
  const Eigen::MatrixXd Ct = U_.transpose() * C * U_;
  const double scale = std::max(T_.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
  const auto bl = blocks(T_);
  // T' Y + Y T = Ct: block (I, J) needs the blocks above it and to its left
  Eigen::MatrixXd Yt = Eigen::MatrixXd::Zero(n, n);
  Blk y, R;
  for (const auto& [i, p] : bl) {
    for (const auto& [j, q] : bl) {
      R = Ct.block(i, j, p, q);
      if (i > 0) R.noalias() -= T_.block(0, i, i, p).transpose() * Yt.block(0, j, i, q);
      if (j > 0) R.noalias() -= Yt.block(i, 0, p, j) * T_.block(0, j, j, q);
      if (!solve_small(kron(Blk(T_.block(i, i, p, p)), Blk(T_.block(j, j, q, q)), false), R, p, q, scale, y)) return false;
      Yt.block(i, j, p, q) = y;
    }
  }
  Y.noalias() = U_ * Yt * U_.transpose();
  return true;
}

bool SchurSolver::stein(const Eigen::MatrixXd& C, Eigen::MatrixXd& Y) const {
  const Eigen::Index n = T_.rows();
  const Eigen::MatrixXd Ct = U_.transpose() * C * U_;
  const auto bl = blocks(T_);
  // T' Y T - Y = Ct, block row by block row; M = Y T holds the finished rows
  Eigen::MatrixXd Yt = Eigen::MatrixXd::Zero(n, n), M = Eigen::MatrixXd::Zero(n, n);
  Blk y, R, YT;
  for (const auto& [i, p] : bl) {
    const Blk Tii = T_.block(i, i, p, p);
    for (const auto& [j, q] : bl) {
      R = Ct.block(i, j, p, q);
      if (i > 0) R.noalias() -= T_.block(0, i, i, p).transpose() * M.block(0, j, i, q);
      if (j > 0) {
        YT.noalias() = Yt.block(i, 0, p, j) * T_.block(0, j, j, q);
        R.noalias() -= Tii.transpose() * YT;
      }
      if (!solve_small(kron(Tii, Blk(T_.block(j, j, q, q)), true), R, p, q, 1.0, y)) return false;
      Yt.block(i, j, p, q) = y;
    }
    M.middleRows(i, p).noalias() = Yt.middleRows(i, p) * T_;
  }
  Y.noalias() = U_ * Yt * U_.transpose();
  return true;
}

bool solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, Eigen::MatrixXd& Y) {
  const SchurSolver s(A);
  return s.ok() && s.lyapunov(C, Y);
}

bool solve_stein(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, Eigen::MatrixXd& Y) {
  const SchurSolver s(A);
  return s.ok() && s.stein(C, Y);
}

} // namespace rig::control
