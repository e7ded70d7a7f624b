// LQR in both time domains, the LQI integral augmentation and the lqrd cost discretization.
#include <algorithm>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <fmt/format.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "rig/control/lqr.hpp"
#include "rig/control/zoh.hpp"

namespace rig::control {

// an LQR cost [Q N; N' R] must be >= 0 (its Schur complement Q - N R^-1 N'): a bare Riccati
// equation may have an indefinite Q, but an indefinite cost has no optimal control to design
void require_semidefinite_cost(const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, const Eigen::MatrixXd& N, const Where& where) {
  if (Q.rows() == 0 || Q.rows() != Q.cols() || R.rows() != R.cols() || !Q.allFinite() || !R.allFinite()) return; // care() says why
  Eigen::MatrixXd S = 0.5 * (Q + Q.transpose());
  if (N.size() != 0 && N.rows() == Q.rows() && N.cols() == R.rows()) {
    const Eigen::LLT<Eigen::MatrixXd> llt(0.5 * (R + R.transpose()));
    if (llt.info() != Eigen::Success) return; // care() refuses R
    S -= N * llt.solve(N.transpose());
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (S + S.transpose()), Eigen::EigenvaluesOnly);
  const double lmin = eig.eigenvalues()(0);
  const double scale = std::max(Q.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
  if (lmin < -1e-12 * scale)
    fail_data(fmt::format("the cost [Q N; N' R] is not positive semidefinite: Q - N R^-1 N' has the eigenvalue {}; "
                          "expected Q >= 0 (and N small enough for R)",
                          lmin),
              where);
}

RiccatiSolution lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                    const Eigen::MatrixXd& N) {
  require_semidefinite_cost(Q, R, N);
  return care(RiccatiProblem{A, B, Q, R, N});
}

RiccatiSolution dlqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                     const Eigen::MatrixXd& N) {
  require_semidefinite_cost(Q, R, N);
  return dare(RiccatiProblem{A, B, Q, R, N});
}

// Van Loan (1978): with F = [A B; 0 0] and W = [Q N; N' R],
// expm([-F' W; 0 F] dt) = [E11 E12; 0 E22], E22 = expm(F dt), and the discrete weights are
// E22' E12 = int_0^dt expm(F s)' W expm(F s) ds.
DiscreteCost discretize_cost(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                             const Eigen::MatrixXd& R, const Eigen::MatrixXd& N, double dt_s) {
  const Discretized zoh = c2d_zoh(A, B, dt_s); // checks A, B and dt
  const Eigen::Index n = A.rows(), m = B.cols(), k = n + m;
  RiccatiProblem p{A, B, Q, R, N};
  validate(p);
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(k, k);
  F.topLeftCorner(n, n) = A;
  F.topRightCorner(n, m) = B;
  Eigen::MatrixXd W(k, k);
  W << p.Q, p.N, p.N.transpose(), p.R;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(2 * k, 2 * k);
  M.topLeftCorner(k, k) = -F.transpose() * dt_s;
  M.topRightCorner(k, k) = W * dt_s;
  M.bottomRightCorner(k, k) = F * dt_s;
  const Eigen::MatrixXd E = M.exp();
  Eigen::MatrixXd Wd = E.bottomRightCorner(k, k).transpose() * E.topRightCorner(k, k);
  Wd = 0.5 * (Wd + Wd.transpose()).eval();
  return {zoh.Ad, zoh.Bd, Wd.topLeftCorner(n, n), Wd.bottomRightCorner(m, m), Wd.topRightCorner(n, m)};
}

RiccatiSolution lqrd(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                     const Eigen::MatrixXd& N, double dt_s) {
  const DiscreteCost d = discretize_cost(A, B, Q, R, N, dt_s);
  return dare(RiccatiProblem{d.Ad, d.Bd, d.Qd, d.Rd, d.Nd});
}

// Appendix A, lines 251-255: A_ext = [A 0; -C 0], B_ext = [B; 0]
Augmented integral_augment(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C, double dt_s) {
  const Eigen::Index n = A.rows(), m = B.cols(), p = C.rows();
  if (C.cols() != n) fail_data(fmt::format("C is {} x {}: expected {} columns (the states)", C.rows(), C.cols(), n));
  Augmented out{Eigen::MatrixXd::Zero(n + p, n + p), Eigen::MatrixXd::Zero(n + p, m)};
  if (dt_s > 0) {
    const Discretized d = c2d_zoh(A, B, dt_s);
    out.A.topLeftCorner(n, n) = d.Ad;
    out.A.bottomLeftCorner(p, n) = (-dt_s * C).array() + 0.0; // + 0 turns -0 into 0
    out.A.bottomRightCorner(p, p).setIdentity();
    out.B.topRows(n) = d.Bd;
  } else {
    out.A.topLeftCorner(n, n) = A;
    out.A.bottomLeftCorner(p, n) = (-C).array() + 0.0;
    out.B.topRows(n) = B;
  }
  return out;
}

} // namespace rig::control
