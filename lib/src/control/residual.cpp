// Residuals of the CARE and DARE in long double (64-bit mantissa on x86-64).
#include <Eigen/Cholesky>

#include "residual.hpp"

namespace rig::control::detail {

namespace {
using MatL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
MatL ext(const Eigen::MatrixXd& m) { return m.cast<long double>(); }
double fro(const MatL& m) { return static_cast<double>(m.norm()); }
} // namespace

// A'X + XA - (XB + N) R^-1 (B'X + N') + Q over ||Q|| + 2||A'X|| + ||(XB+N) R^-1 (B'X+N')||
Residual care_residual_ext(const RiccatiProblem& p, const Eigen::MatrixXd& Xd) {
  const MatL X = ext(Xd), A = ext(p.A), B = ext(p.B), Q = ext(p.Q), R = ext(p.R), N = ext(p.N);
  const MatL S = X * B + N;
  const MatL quad = S * R.llt().solve(S.transpose());
  const MatL AX = A.transpose() * X;
  const MatL res = AX + AX.transpose() - quad + Q;
  Residual r{res.cast<double>(), fro(res), 0};
  const double denom = fro(Q) + 2 * fro(AX) + fro(quad);
  r.relative = denom > 0 ? r.norm / denom : r.norm;
  return r;
}

// A'XA - X - (A'XB + N)(R + B'XB)^-1(B'XA + N') + Q over the sum of the terms' norms
Residual dare_residual_ext(const RiccatiProblem& p, const Eigen::MatrixXd& Xd) {
  const MatL X = ext(Xd), A = ext(p.A), B = ext(p.B), Q = ext(p.Q), R = ext(p.R), N = ext(p.N);
  const MatL S = A.transpose() * X * B + N;
  const MatL W = R + B.transpose() * X * B;
  const MatL quad = S * W.ldlt().solve(S.transpose());
  const MatL AXA = A.transpose() * X * A;
  const MatL res = AXA - X - quad + Q;
  Residual r{res.cast<double>(), fro(res), 0};
  const double denom = fro(Q) + fro(AXA) + fro(X) + fro(quad);
  r.relative = denom > 0 ? r.norm / denom : r.norm;
  return r;
}

} // namespace rig::control::detail
