// Residuals of the CARE and DARE in long double (64-bit mantissa on x86-64), with plain loops:
// Eigen's generic kernels for long double allocate and pack, which costs more than the sums.
// The problem's matrices are read as they are (double); only products are held in long double.
#include <cmath>
#include <vector>

#include "residual.hpp"

namespace rig::control::detail {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;

// a small dense long double matrix, row-major
struct Mat {
  Index r = 0, c = 0;
  std::vector<long double> v;
  Mat(Index rows, Index cols) : r(rows), c(cols), v(static_cast<std::size_t>(rows * cols), 0.0L) {}
  [[nodiscard]] Index rows() const { return r; }
  [[nodiscard]] Index cols() const { return c; }
  long double& operator()(Index i, Index j) { return v[static_cast<std::size_t>(i * c + j)]; }
  long double operator()(Index i, Index j) const { return v[static_cast<std::size_t>(i * c + j)]; }
};

// a' b (ta) or a b, each a double or a long double matrix, summed in long double
template <class L, class R>
Mat mul(const L& a, const R& b, bool ta) {
  const Index n = ta ? a.cols() : a.rows(), k = ta ? a.rows() : a.cols();
  Mat out(n, b.cols());
  for (Index i = 0; i < n; ++i)
    for (Index l = 0; l < k; ++l) {
      const long double x = ta ? a(l, i) : a(i, l);
      if (x == 0.0L) continue; // A and B are mostly sparse
      long double* o = &out(i, 0);
      for (Index j = 0; j < b.cols(); ++j) o[j] += x * static_cast<long double>(b(l, j));
    }
  return out;
}

void add(Mat& m, const MatrixXd& d) {
  for (Index i = 0; i < m.r; ++i)
    for (Index j = 0; j < m.c; ++j) m(i, j) += d(i, j);
}

// S W^-1 S' for a symmetric positive definite W (Cholesky in long double)
Mat quadratic(const Mat& S, Mat W) {
  const Index m = W.r, n = S.r;
  for (Index j = 0; j < m; ++j) {
    long double d = W(j, j);
    for (Index k = 0; k < j; ++k) d -= W(j, k) * W(j, k);
    d = std::sqrt(std::max(d, 0.0L));
    W(j, j) = d;
    for (Index i = j + 1; i < m; ++i) {
      long double s = W(i, j);
      for (Index k = 0; k < j; ++k) s -= W(i, k) * W(j, k);
      W(i, j) = d > 0 ? s / d : 0.0L;
    }
  }
  // F = S L^-T (rows of S solved against L), then S W^-1 S' = F F'
  Mat F(n, m);
  for (Index r = 0; r < n; ++r)
    for (Index j = 0; j < m; ++j) {
      long double s = S(r, j);
      for (Index k = 0; k < j; ++k) s -= F(r, k) * W(j, k);
      F(r, j) = W(j, j) > 0 ? s / W(j, j) : 0.0L;
    }
  Mat out(n, n);
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j <= i; ++j) {
      long double s = 0;
      for (Index k = 0; k < m; ++k) s += F(i, k) * F(j, k);
      out(i, j) = out(j, i) = s;
    }
  return out;
}

Mat widened(const MatrixXd& d) {
  Mat m(d.rows(), d.cols());
  add(m, d);
  return m;
}

double fro(const Mat& m) {
  long double s = 0;
  for (long double x : m.v) s += x * x;
  return static_cast<double>(std::sqrt(s));
}

Residual finish(const Mat& res, double denom) {
  Residual r{MatrixXd(res.r, res.c), fro(res), 0};
  for (Index i = 0; i < res.r; ++i)
    for (Index j = 0; j < res.c; ++j) r.matrix(i, j) = static_cast<double>(res(i, j));
  r.relative = denom > 0 ? r.norm / denom : r.norm;
  return r;
}

} // namespace

// A'X + XA - (XB + N) R^-1 (B'X + N') + Q over ||Q|| + 2||A'X|| + ||(XB+N) R^-1 (B'X+N')||
Residual care_residual_ext(const RiccatiProblem& p, const MatrixXd& X) {
  Mat S = mul(X, p.B, false);
  add(S, p.N);
  const Mat quad = quadratic(S, widened(p.R));
  const Mat AX = mul(p.A, X, true);
  Mat res(X.rows(), X.cols());
  for (Index i = 0; i < X.rows(); ++i)
    for (Index j = 0; j < X.cols(); ++j) res(i, j) = AX(i, j) + AX(j, i) - quad(i, j) + p.Q(i, j);
  return finish(res, p.Q.norm() + 2 * fro(AX) + fro(quad));
}

// A'XA - X - (A'XB + N)(R + B'XB)^-1(B'XA + N') + Q over the sum of the terms' norms
Residual dare_residual_ext(const RiccatiProblem& p, const MatrixXd& X) {
  const Mat AtX = mul(p.A, X, true);
  Mat S = mul(AtX, p.B, false);
  add(S, p.N);
  Mat W = mul(p.B, mul(X, p.B, false), true);
  add(W, p.R);
  const Mat quad = quadratic(S, W);
  const Mat AXA = mul(AtX, p.A, false);
  Mat res(X.rows(), X.cols());
  for (Index i = 0; i < X.rows(); ++i)
    for (Index j = 0; j < X.cols(); ++j) res(i, j) = AXA(i, j) - X(i, j) - quad(i, j) + p.Q(i, j);
  return finish(res, p.Q.norm() + fro(AXA) + X.norm() + fro(quad));
}

} // namespace rig::control::detail
