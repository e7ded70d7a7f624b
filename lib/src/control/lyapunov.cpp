// Bartels-Stewart on the real Schur form A = U T U' (T quasi-upper-triangular: 1x1 blocks for
// real eigenvalues, 2x2 for complex pairs): the equation becomes block-triangular in
// Y~ = U' Y U and is solved block by block, each block a Sylvester equation of size at most 2x2
// (a 4x4 linear system by Kronecker products), then Y = U Y~ U'.
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Eigenvalues>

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

// solves K vec(Y) = vec(R) for a p x q block by Gaussian elimination with complete pivoting
// (as LAPACK's DLASY2 does for these systems); false if K is numerically singular
bool solve_small(const Small& K, const Blk& R, Eigen::Index p, Eigen::Index q, double scale, Blk& Y) {
  const double tol = 8.0 * std::numeric_limits<double>::epsilon() * scale;
  const int n = static_cast<int>(p * q);
  Y.resize(p, q);
  if (n == 1) {
    // 1 x 1: a scalar division (most blocks)
    if (std::abs(K(0, 0)) <= tol) return false;
    Y(0, 0) = R(0, 0) / K(0, 0);
    return true;
  }
  double a[4][4], x[4];
  int col[4] = {0, 1, 2, 3}; // the unknown each column of a stands for
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) a[i][j] = K(i, j);
    x[i] = R(i % p, i / p);
  }
  for (int k = 0; k < n; ++k) {
    int pi = k, pj = k;
    for (int i = k; i < n; ++i)
      for (int j = k; j < n; ++j)
        if (std::abs(a[i][j]) > std::abs(a[pi][pj])) pi = i, pj = j;
    if (std::abs(a[pi][pj]) <= tol) return false;
    if (pi != k) {
      std::swap(a[pi], a[k]);
      std::swap(x[pi], x[k]);
    }
    if (pj != k) {
      for (int i = 0; i < n; ++i) std::swap(a[i][pj], a[i][k]);
      std::swap(col[pj], col[k]);
    }
    for (int i = k + 1; i < n; ++i) {
      const double f = a[i][k] / a[k][k];
      for (int j = k + 1; j < n; ++j) a[i][j] -= f * a[k][j];
      x[i] -= f * x[k];
    }
  }
  double y[4];
  for (int k = n - 1; k >= 0; --k) {
    double s = x[k];
    for (int j = k + 1; j < n; ++j) s -= a[k][j] * y[j];
    y[k] = s / a[k][k];
  }
  for (int k = 0; k < n; ++k) Y(col[k] % p, col[k] / p) = y[k];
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

// U' C U and U Y U'; small ones by coefficient loops, which beat the packed GEMM kernels below
// about 24 x 24 (the size of most control designs)
constexpr Eigen::Index lazy_below = 24;

Eigen::MatrixXd SchurSolver::to_schur(const Eigen::MatrixXd& C) const {
  if (C.rows() > lazy_below) return U_.transpose() * C * U_;
  const Eigen::MatrixXd CU = C.lazyProduct(U_);
  return U_.transpose().lazyProduct(CU);
}

Eigen::MatrixXd SchurSolver::from_schur(const Eigen::MatrixXd& Yt) const {
  if (Yt.rows() > lazy_below) return U_ * Yt * U_.transpose();
  const Eigen::MatrixXd YU = Yt.lazyProduct(U_.transpose());
  return U_.lazyProduct(YU);
}

bool SchurSolver::lyapunov(const Eigen::MatrixXd& C, Eigen::MatrixXd& Y) const {
  const Eigen::Index n = T_.rows();
  const Eigen::MatrixXd Ct = to_schur(C);
  const double scale = std::max(T_.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
  const auto bl = blocks(T_);
  // T' Y + Y T = Ct: block (I, J) needs the blocks above it and to its left, which leave
  // R = Ct_IJ - sum_{K<I} T_KI' Y_KJ - sum_{L<J} Y_IL T_LJ (plain loops: the blocks are 1 or 2 wide)
  Eigen::MatrixXd Yt = Eigen::MatrixXd::Zero(n, n);
  Blk y, R;
  for (const auto& [i, p] : bl) {
    for (const auto& [j, q] : bl) {
      R.resize(p, q);
      for (Eigen::Index b = 0; b < q; ++b) {
        const double* ycol = Yt.col(j + b).data();
        const double* tcol = T_.col(j + b).data();
        for (Eigen::Index a = 0; a < p; ++a) {
          const double* t = T_.col(i + a).data();
          double s = Ct(i + a, j + b);
          for (Eigen::Index k = 0; k < i; ++k) s -= t[k] * ycol[k];
          for (Eigen::Index l = 0; l < j; ++l) s -= Yt(i + a, l) * tcol[l];
          R(a, b) = s;
        }
      }
      if (!solve_small(kron(Blk(T_.block(i, i, p, p)), Blk(T_.block(j, j, q, q)), false), R, p, q, scale, y)) return false;
      Yt.block(i, j, p, q) = y;
    }
  }
  Y = from_schur(Yt);
  return true;
}

bool SchurSolver::stein(const Eigen::MatrixXd& C, Eigen::MatrixXd& Y) const {
  const Eigen::Index n = T_.rows();
  const Eigen::MatrixXd Ct = to_schur(C);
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
  Y = from_schur(Yt);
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
