// DARE by the structured doubling algorithm (SDA; Chu, Fan, Lin 2005), then Newton (Hewer)
// refinement.
//
// Why this route: like the CARE, the Schur-vector method needs an ordered Schur/QZ form Eigen
// lacks. SDA works on the symplectic pencil's structure directly with one LU per step, needs no
// inverse of A (unlike the sign function of the Cayley transform), and converges quadratically
// when no eigenvalue lies on the unit circle. Newton steps (each a Stein equation) then polish X.
// A stable closed loop proves (A, B) stabilizable, so the PBH test runs only to explain a failure.
#include <cmath>
#include <utility>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <fmt/format.h>

#include "rig/control/lti.hpp"
#include "rig/control/lyapunov.hpp"
#include "rig/control/riccati.hpp"
#include "reduced.hpp"
#include "residual.hpp"

namespace rig::control {

namespace {

using Eigen::MatrixXd;

MatrixXd gain(const RiccatiProblem& p, const MatrixXd& X) {
  const MatrixXd W = p.R + p.B.transpose() * X * p.B;
  return W.ldlt().solve(p.B.transpose() * X * p.A + p.N.transpose());
}

// the reason there is no stabilizing solution: an uncontrollable mode outside the unit circle
// (PBH), else eigenvalues of the symplectic pencil on or near the unit circle
[[noreturn]] void no_solution(const RiccatiProblem& p, const std::string& what) {
  if (const auto bad = uncontrollable_modes(p.A, p.B, true, false); !bad.empty())
    fail_operation(fmt::format("no stabilizing solution: (A, B) is not stabilizable, the mode at {}{:+}i (|lambda| = {:.6g}) "
                               "cannot be moved by B (PBH margin {:.3g})",
                               bad.front().eigenvalue.real(), bad.front().eigenvalue.imag(), std::abs(bad.front().eigenvalue),
                               bad.front().margin));
  fail_operation("no stabilizing solution: " + what);
}

} // namespace

RiccatiSolution dare(RiccatiProblem p, const Where& where) {
  validate(p, where);
  const Eigen::Index n = p.A.rows();

  // remove the cross term: A_r = A - B R^-1 N', Q_r = Q - N R^-1 N', G = B R^-1 B'
  detail::Reduced red = detail::remove_cross_term(p);
  MatrixXd Ak = std::move(red.A);
  MatrixXd H = std::move(red.Q);
  MatrixXd G = std::move(red.G);

  // doubling: W = I + G H; A <- A W^-1 A; G <- G + A W^-1 G A'; H <- H + A' H W^-1 A
  RiccatiSolution sol;
  const MatrixXd I = MatrixXd::Identity(n, n);
  bool converged = false;
  for (sol.iterations = 1; sol.iterations <= 100; ++sol.iterations) {
    const Eigen::PartialPivLU<MatrixXd> lu(I + G * H);
    const MatrixXd V1 = lu.solve(Ak);
    const MatrixXd V2 = lu.solve(G);
    MatrixXd Hn = H + Ak.transpose() * H * V1;
    MatrixXd Gn = G + Ak * V2 * Ak.transpose();
    Ak = (Ak * V1).eval();
    Hn = 0.5 * (Hn + Hn.transpose()).eval();
    Gn = 0.5 * (Gn + Gn.transpose()).eval();
    if (!Hn.allFinite() || !Gn.allFinite() || !Ak.allFinite()) break;
    const double delta = (Hn - H).norm() / std::max(Hn.norm(), std::numeric_limits<double>::min());
    H.swap(Hn);
    G.swap(Gn);
    if (delta < 1e-15 * static_cast<double>(n) || Ak.norm() < 1e-300) {
      converged = true;
      break;
    }
  }
  if (!converged)
    no_solution(p, "the symplectic pencil has eigenvalues on (or too near) the unit circle");
  MatrixXd X = H;

  // Newton refinement: (A - B K)' D (A - B K) - D = -Res(X), kept while it helps
  // the closed loop's Schur form is computed once: later steps reuse it (simplified Newton,
  // converging at the rate ||dX|| cond, which is tiny once X is close)
  detail::Residual r = detail::dare_residual_ext(p, X);
  const SchurSolver closed_loop(p.A - p.B * gain(p, X));
  if (closed_loop.ok())
    sol.refinements += detail::newton_refine(
        X, r, [&](const MatrixXd& Xk) { return detail::dare_residual_ext(p, Xk); },
        [&](const MatrixXd& rhs, MatrixXd& D) { return closed_loop.stein(rhs, D); });

  sol.X = X;
  sol.K = gain(p, X);
  sol.poles = sorted_eigenvalues(p.A - p.B * sol.K);
  sol.residual = r.relative;
  sol.method = "dare-sda-newton";
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(std::abs(sol.poles(i)) < 1.0))
      no_solution(p, fmt::format("the closed loop keeps the pole {}{:+}i with |z| = {:.6g} (pencil eigenvalues on or near "
                                 "the unit circle)",
                                 sol.poles(i).real(), sol.poles(i).imag(), std::abs(sol.poles(i))));
  return sol;
}

} // namespace rig::control
