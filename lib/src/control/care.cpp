// CARE by the matrix sign function of the Hamiltonian, then Newton (Kleinman) refinement.
//
// Why this route: Eigen has no ordered real Schur form, so the Schur-vector method (SLICOT
// SB02MD, scipy) would need hand-written block swaps. The sign function (Roberts 1971; Byers
// 1987) needs only LU inverses: sign(H) = W gives the stable invariant subspace [I; X] as the
// null space of W + I. Determinant scaling makes it converge in ~10 steps. Its accuracy is
// limited by the conditioning of the subspace, so Newton steps on the Riccati equation itself
// (each a Lyapunov solve, Bartels-Stewart on a complex Schur form) bring the residual to the
// rounding level; a step is kept only if it lowers the residual. A stable closed loop proves
// (A, B) stabilizable, so the PBH test runs only to explain a failure.
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>
#include <fmt/format.h>

#include "rig/control/lti.hpp"
#include "rig/control/lyapunov.hpp"
#include "rig/control/riccati.hpp"
#include "residual.hpp"

namespace rig::control {

namespace {

using Eigen::MatrixXd;

// the sign of H by the scaled Newton iteration Z <- (Z/c + c Z^-1)/2; false if it fails.
// Convergence is quadratic, so a step below 1e-7 leaves an error near 1e-14 (Higham 2008,
// sec. 5.8), which the Newton refinement removes.
template <class Mat>
bool matrix_sign(Mat& Z, int& iterations) {
  const Eigen::Index n2 = Z.rows();
  double prev = std::numeric_limits<double>::infinity();
  bool scale = true;
  for (iterations = 1; iterations <= 100; ++iterations) {
    const Eigen::PartialPivLU<Mat> lu(Z);
    // |det Z|^(1/2n) from the LU diagonal, in logs to stay in range
    double logdet = 0.0;
    for (Eigen::Index i = 0; i < n2; ++i) logdet += std::log(std::abs(lu.matrixLU()(i, i)));
    if (!std::isfinite(logdet)) return false; // singular: an eigenvalue at zero
    const double c = scale ? std::exp(logdet / static_cast<double>(n2)) : 1.0;
    Mat next = 0.5 * (Z / c + c * lu.inverse());
    if (!next.allFinite()) return false;
    const double delta = (next - Z).template lpNorm<1>() / next.template lpNorm<1>();
    Z.swap(next);
    if (delta < 1e-2) scale = false; // scaling only helps far from convergence
    if (delta < 1e-7 && !scale) return true;
    // stagnation at the rounding level of an ill-conditioned problem
    if (delta < 1e-8 && delta > 0.5 * prev) return true;
    prev = delta;
  }
  return false;
}

// the reason there is no stabilizing solution: an uncontrollable unstable mode (PBH), else
// Hamiltonian eigenvalues on or near the imaginary axis (`what` says how that showed)
[[noreturn]] void no_solution(const RiccatiProblem& p, const std::string& what) {
  if (const auto bad = uncontrollable_modes(p.A, p.B, false, false); !bad.empty())
    fail_operation(fmt::format("no stabilizing solution: (A, B) is not stabilizable, the mode at {}{:+}i cannot be moved "
                               "by B (PBH margin {:.3g})",
                               bad.front().eigenvalue.real(), bad.front().eigenvalue.imag(), bad.front().margin));
  fail_operation("no stabilizing solution: " + what);
}

} // namespace

RiccatiSolution care(RiccatiProblem p, const Where& where) {
  validate(p, where);
  const Eigen::Index n = p.A.rows();

  // remove the cross term: A_r = A - B R^-1 N', Q_r = Q - N R^-1 N', G = B R^-1 B'
  const Eigen::LLT<MatrixXd> llt(p.R);
  const MatrixXd LiBt = llt.matrixL().solve(p.B.transpose());
  const MatrixXd LiNt = llt.matrixL().solve(p.N.transpose());
  const MatrixXd Ar = p.A - LiBt.transpose() * LiNt;
  MatrixXd Qr = p.Q - LiNt.transpose() * LiNt;
  MatrixXd G = LiBt.transpose() * LiBt;
  Qr = 0.5 * (Qr + Qr.transpose()).eval();

  // scale X by sigma so that Q and G weigh alike in H = [A, -sG; -Q/s, -A']
  const double gq = G.norm(), qq = Qr.norm();
  const double sigma = (gq > 0 && qq > 0) ? std::sqrt(qq / gq) : 1.0;
  MatrixXd Z(2 * n, 2 * n);
  Z << Ar, -sigma * G, -Qr / sigma, -Ar.transpose();

  RiccatiSolution sol;
  // small problems on the stack (no heap traffic in the iteration)
  bool converged = false;
  if (2 * n <= 24) {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 24, 24> Zs = Z;
    converged = matrix_sign(Zs, sol.iterations);
    Z = Zs;
  } else {
    converged = matrix_sign(Z, sol.iterations);
  }
  if (!converged)
    no_solution(p, "the Hamiltonian has eigenvalues on (or too near) the imaginary axis");

  // [W12; W22 + I] Xs = -[W11 + I; W21], least squares, X = sigma Xs
  MatrixXd lhs(2 * n, n), rhs(2 * n, n);
  lhs << Z.topRightCorner(n, n), Z.bottomRightCorner(n, n) + MatrixXd::Identity(n, n);
  rhs << Z.topLeftCorner(n, n) + MatrixXd::Identity(n, n), Z.bottomLeftCorner(n, n);
  const Eigen::ColPivHouseholderQR<MatrixXd> qr(lhs);
  if (qr.rank() < n) no_solution(p, "the stable invariant subspace of the Hamiltonian has no graph form");
  MatrixXd X = -sigma * qr.solve(rhs);
  X = 0.5 * (X + X.transpose()).eval();

  // Newton refinement: (A - G X)' D + D (A - G X) = -Res(X), kept while it helps
  // the closed loop's Schur form is computed once: later steps reuse it (simplified Newton,
  // converging at the rate ||dX|| cond, which is tiny once X is close)
  detail::Residual r = detail::care_residual_ext(p, X);
  const SchurSolver closed_loop(Ar - G * X);
  if (closed_loop.ok())
    sol.refinements += detail::newton_refine(
        X, r, [&](const MatrixXd& Xk) { return detail::care_residual_ext(p, Xk); },
        [&](const MatrixXd& rhs, MatrixXd& D) { return closed_loop.lyapunov(rhs, D); });

  sol.X = X;
  sol.K = p.R.llt().solve(p.B.transpose() * X + p.N.transpose());
  sol.poles = sorted_eigenvalues(p.A - p.B * sol.K);
  sol.residual = r.relative;
  sol.method = "care-sign-newton";
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(sol.poles(i).real() < 0))
      no_solution(p, fmt::format("the closed loop keeps the pole {}{:+}i (Hamiltonian eigenvalues on or near the imaginary "
                                 "axis)",
                                 sol.poles(i).real(), sol.poles(i).imag()));
  return sol;
}

} // namespace rig::control
