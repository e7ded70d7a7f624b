// Residuals of the CARE and DARE in long double (64-bit mantissa on x86-64), with plain loops:
// Eigen's generic kernels for long double allocate and pack, which costs more than the sums.
#include <cmath>
#include <vector>

#include "residual.hpp"

namespace rig::control::detail {

namespace {

// a small dense long double matrix, row-major
struct Mat {
  Eigen::Index r = 0, c = 0;
  std::vector<long double> v;
  Mat(Eigen::Index rows, Eigen::Index cols) : r(rows), c(cols), v(static_cast<std::size_t>(rows * cols), 0.0L) {}
  explicit Mat(const Eigen::MatrixXd& m) : Mat(m.rows(), m.cols()) {
    for (Eigen::Index i = 0; i < r; ++i)
      for (Eigen::Index j = 0; j < c; ++j) (*this)(i, j) = m(i, j);
  }
  long double& operator()(Eigen::Index i, Eigen::Index j) { return v[static_cast<std::size_t>(i * c + j)]; }
  long double operator()(Eigen::Index i, Eigen::Index j) const { return v[static_cast<std::size_t>(i * c + j)]; }
};

// a' b (ta) or a b
Mat mul(const Mat& a, const Mat& b, bool ta) {
  const Eigen::Index n = ta ? a.c : a.r, k = ta ? a.r : a.c;
  Mat out(n, b.c);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index l = 0; l < k; ++l) {
      const long double x = ta ? a(l, i) : a(i, l);
      if (x == 0.0L) continue;
      for (Eigen::Index j = 0; j < b.c; ++j) out(i, j) += x * b(l, j);
    }
  return out;
}

// S W^-1 S' for a symmetric positive definite W (Cholesky in long double)
Mat quadratic(const Mat& S, Mat W) {
  const Eigen::Index m = W.r, n = S.r;
  for (Eigen::Index j = 0; j < m; ++j) {
    long double d = W(j, j);
    for (Eigen::Index k = 0; k < j; ++k) d -= W(j, k) * W(j, k);
    d = std::sqrt(std::max(d, 0.0L));
    W(j, j) = d;
    for (Eigen::Index i = j + 1; i < m; ++i) {
      long double s = W(i, j);
      for (Eigen::Index k = 0; k < j; ++k) s -= W(i, k) * W(j, k);
      W(i, j) = d > 0 ? s / d : 0.0L;
    }
  }
  // F = S L^-T (rows of S solved against L), then S W^-1 S' = F F'
  Mat F(n, m);
  for (Eigen::Index r = 0; r < n; ++r)
    for (Eigen::Index j = 0; j < m; ++j) {
      long double s = S(r, j);
      for (Eigen::Index k = 0; k < j; ++k) s -= F(r, k) * W(j, k);
      F(r, j) = W(j, j) > 0 ? s / W(j, j) : 0.0L;
    }
  Mat out(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j <= i; ++j) {
      long double s = 0;
      for (Eigen::Index k = 0; k < m; ++k) s += F(i, k) * F(j, k);
      out(i, j) = out(j, i) = s;
    }
  return out;
}

double fro(const Mat& m) {
  long double s = 0;
  for (long double x : m.v) s += x * x;
  return static_cast<double>(std::sqrt(s));
}

Residual finish(const Mat& res, double denom) {
  Residual r{Eigen::MatrixXd(res.r, res.c), fro(res), 0};
  for (Eigen::Index i = 0; i < res.r; ++i)
    for (Eigen::Index j = 0; j < res.c; ++j) r.matrix(i, j) = static_cast<double>(res(i, j));
  r.relative = denom > 0 ? r.norm / denom : r.norm;
  return r;
}

} // namespace

// A'X + XA - (XB + N) R^-1 (B'X + N') + Q over ||Q|| + 2||A'X|| + ||(XB+N) R^-1 (B'X+N')||
Residual care_residual_ext(const RiccatiProblem& p, const Eigen::MatrixXd& Xd) {
  const Mat X(Xd), A(p.A), B(p.B), Q(p.Q), R(p.R), N(p.N);
  Mat S = mul(X, B, false);
  for (std::size_t i = 0; i < S.v.size(); ++i) S.v[i] += N.v[i];
  const Mat quad = quadratic(S, R);
  const Mat AX = mul(A, X, true);
  Mat res(X.r, X.c);
  for (Eigen::Index i = 0; i < X.r; ++i)
    for (Eigen::Index j = 0; j < X.c; ++j) res(i, j) = AX(i, j) + AX(j, i) - quad(i, j) + Q(i, j);
  return finish(res, fro(Q) + 2 * fro(AX) + fro(quad));
}

// A'XA - X - (A'XB + N)(R + B'XB)^-1(B'XA + N') + Q over the sum of the terms' norms
Residual dare_residual_ext(const RiccatiProblem& p, const Eigen::MatrixXd& Xd) {
  const Mat X(Xd), A(p.A), B(p.B), Q(p.Q), R(p.R), N(p.N);
  const Mat AtX = mul(A, X, true);
  Mat S = mul(AtX, B, false);
  for (std::size_t i = 0; i < S.v.size(); ++i) S.v[i] += N.v[i];
  Mat W = mul(B, mul(X, B, false), true);
  for (std::size_t i = 0; i < W.v.size(); ++i) W.v[i] += R.v[i];
  const Mat quad = quadratic(S, W);
  const Mat AXA = mul(AtX, A, false);
  Mat res(X.r, X.c);
  for (Eigen::Index i = 0; i < X.r; ++i)
    for (Eigen::Index j = 0; j < X.c; ++j) res(i, j) = AXA(i, j) - X(i, j) - quad(i, j) + Q(i, j);
  return finish(res, fro(Q) + fro(AXA) + fro(X) + fro(quad));
}

} // namespace rig::control::detail
