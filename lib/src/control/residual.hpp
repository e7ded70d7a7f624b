#pragma once
// Riccati residuals evaluated in extended precision (long double), so that the Newton steps
// are mixed-precision iterative refinement: the error of X falls to the rounding level of X
// itself instead of stalling at cond * eps.
#include <limits>

#include <Eigen/Core>

#include "rig/control/riccati.hpp"

namespace rig::control::detail {

struct Residual {
  Eigen::MatrixXd matrix; //!< the residual, rounded to double
  double norm = 0;        //!< its Frobenius norm
  double relative = 0;    //!< norm over the norms of the equation's terms
};

Residual care_residual_ext(const RiccatiProblem& p, const Eigen::MatrixXd& X);
Residual dare_residual_ext(const RiccatiProblem& p, const Eigen::MatrixXd& X);

//! Newton refinement shared by CARE and DARE: X += D, with D from `step(-residual, D)` (a
//! Lyapunov or Stein solve on the closed loop), kept while the residual falls (at most 8 steps).
//! Returns the number of steps kept; `r` ends as the residual of the final X.
template <typename ResidualOf, typename Step>
int newton_refine(Eigen::MatrixXd& X, Residual& r, ResidualOf residual_of, Step step) {
  int kept = 0;
  // after the first step (which removes most of the error of the sign function or doubling
  // solution), a relative residual below half the unit roundoff is what rounding the exact X
  // to double would leave: a further step is unlikely to help and costs as much again
  constexpr double floor = 0.5 * std::numeric_limits<double>::epsilon();
  for (int k = 0; k < 8 && r.relative > (k == 0 ? 0.0 : floor); ++k) {
    Eigen::MatrixXd D;
    if (!step(-r.matrix, D)) break;
    Eigen::MatrixXd X1 = X + D;
    X1 = 0.5 * (X1 + X1.transpose()).eval();
    Residual r1 = residual_of(X1);
    if (!(r1.norm < r.norm)) break;
    X.swap(X1);
    r = std::move(r1);
    ++kept;
    if (D.norm() <= 4e-16 * X.norm()) break; // the step no longer changes X
  }
  return kept;
}

} // namespace rig::control::detail
