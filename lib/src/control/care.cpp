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
#include "reduced.hpp"
#include "residual.hpp"

namespace rig::control {

namespace {

using Eigen::MatrixXd;

// one Gauss-Jordan step on the n x n column-major z: every row loses f(i) times row k. Cloned
// for AVX2 where the CPU has it (no FMA: the products round as in the baseline build, so the
// results are the same bytes on every x86-64)
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
void eliminate(double* z, const double* f, Eigen::Index n, Eigen::Index k) {
  for (Eigen::Index j = 0; j < n; ++j) {
    const double r = z[j * n + k];
    if (r == 0.0) continue;
    double* col = z + j * n;
    for (Eigen::Index i = 0; i < n; ++i) col[i] -= f[i] * r;
  }
}

// Z <- Z^-1 in place by Gauss-Jordan elimination with partial pivoting: n^3 multiply-adds (a
// quarter fewer than an LU followed by two triangular solves against I), in contiguous column
// loops, no heap. `logdet`, if given, gets log|det Z|. False if a pivot is zero (or NaN).
template <class Mat>
bool invert_in_place(Mat& Z, double* logdet) {
  const Eigen::Index n = Z.rows();
  constexpr int cap = Mat::MaxRowsAtCompileTime; // on the stack when Mat is
  Eigen::Matrix<Eigen::Index, Eigen::Dynamic, 1, 0, cap, 1> swapped(n);
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, cap, 1> f(n);
  double* z = Z.data();
  // |det Z| = mantissa * 2^exponent, renormalized at each pivot (no overflow, no logs)
  double mantissa = 1.0;
  long exponent = 0;
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::Index p = k;
    double largest = std::abs(z[k * n + k]);
    for (Eigen::Index i = k + 1; i < n; ++i) {
      const double a = std::abs(z[k * n + i]);
      if (a > largest) largest = a, p = i;
    }
    const double pivot = z[k * n + p];
    if (!(largest > 0.0)) return false;
    if (logdet != nullptr) {
      int e = 0;
      mantissa = std::frexp(mantissa * largest, &e);
      exponent += e;
    }
    swapped(k) = p;
    if (p != k) Z.row(k).swap(Z.row(p));
    // the multipliers leave column k, which becomes e_k, then row k is scaled by 1/pivot
    for (Eigen::Index i = 0; i < n; ++i) f(i) = z[k * n + i];
    f(k) = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) z[k * n + i] = 0.0;
    z[k * n + k] = 1.0;
    const double inv = 1.0 / pivot;
    for (Eigen::Index j = 0; j < n; ++j) z[j * n + k] *= inv;
    eliminate(z, f.data(), n, k);
  }
  // row swaps of Z are column swaps of Z^-1, undone in reverse order
  for (Eigen::Index k = n - 1; k >= 0; --k)
    if (swapped(k) != k) Z.col(k).swap(Z.col(swapped(k)));
  if (logdet != nullptr) *logdet = std::log(mantissa) + static_cast<double>(exponent) * std::log(2.0);
  return true;
}

// the sign of H by the scaled Newton iteration Z <- (Z/c + c Z^-1)/2; false if it fails.
// Convergence is quadratic, so a step below 1e-7 leaves an error near 1e-14 (Higham 2008,
// sec. 5.8), which the Newton refinement removes.
template <class Mat>
bool matrix_sign(Mat& Z, int& iterations) {
  const Eigen::Index n2 = Z.rows();
  double prev = std::numeric_limits<double>::infinity();
  bool scale = true;
  Mat inverse(n2, n2);
  for (iterations = 1; iterations <= 100; ++iterations) {
    inverse = Z;
    // c = |det Z|^(1/2n), from the pivots as mantissa and exponent to stay in range
    double logdet = 0.0;
    if (!invert_in_place(inverse, scale ? &logdet : nullptr)) return false; // singular: an eigenvalue at zero
    const double c = scale ? std::exp(logdet / static_cast<double>(n2)) : 1.0;
    Mat next = (0.5 / c) * Z + (0.5 * c) * inverse;
    const double delta = (next - Z).template lpNorm<1>() / next.template lpNorm<1>();
    if (!std::isfinite(delta)) return false; // an entry of Z overflowed (or is NaN)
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
  const detail::Reduced red = detail::remove_cross_term(p);
  const MatrixXd& Ar = red.A;
  const MatrixXd& Qr = red.Q;
  const MatrixXd& G = red.G;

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
