#pragma once
// Riccati residuals evaluated in extended precision (long double), so that the Newton steps
// are mixed-precision iterative refinement: the error of X falls to the rounding level of X
// itself instead of stalling at cond * eps.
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
  for (int k = 0; k < 8 && r.relative > 0; ++k) {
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
