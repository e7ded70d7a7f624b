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

} // namespace rig::control::detail
