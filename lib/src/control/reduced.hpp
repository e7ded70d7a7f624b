#pragma once
// The Riccati problem without its cross term, as both solvers start from it:
//   A_r = A - B R^-1 N',  Q_r = Q - N R^-1 N',  G = B R^-1 B'
// (by the Cholesky factor L of R: with Bt = L^-1 B' and Nt = L^-1 N', G = Bt' Bt and so on).
#include <Eigen/Core>

#include "rig/control/riccati.hpp"

namespace rig::control::detail {

struct Reduced {
  Eigen::MatrixXd A, Q, G; //!< A_r, Q_r (symmetrized), G
};

//! The reduced problem of a validated p (R positive definite).
Reduced remove_cross_term(const RiccatiProblem& p);

} // namespace rig::control::detail
