#pragma once
// Algebraic Riccati equations, continuous (CARE) and discrete (DARE), with the cross term N.
//   CARE: A'X + XA - (XB + N) R^-1 (B'X + N') + Q = 0
//   DARE: A'XA - X - (A'XB + N) (R + B'XB)^-1 (B'XA + N') + Q = 0
#include <complex>
#include <string>

#include <Eigen/Core>

#include "rig/io/error.hpp"

namespace rig::control {

//! A Riccati problem: A (n x n), B (n x m), Q (n x n, symmetric), R (m x m, symmetric
//! positive definite), N (n x m, zero when empty).
struct RiccatiProblem {
  Eigen::MatrixXd A, B, Q, R, N;
};

//! The stabilizing solution and what it gives.
struct RiccatiSolution {
  Eigen::MatrixXd X;                   //!< the symmetric stabilizing solution
  Eigen::MatrixXd K;                   //!< the optimal gain, u = -K x
  Eigen::VectorXcd poles;              //!< eigenvalues of A - B K, sorted by real part then imaginary
  double residual = 0.0;               //!< ||Riccati(X)||_F / (||Q||_F + ||A'X + XA||_F + ||XGX||_F) (CARE; analogous for DARE)
  int iterations = 0;                  //!< sign-function (CARE) or doubling (DARE) steps
  int refinements = 0;                 //!< Newton refinement steps taken
  std::string method;                  //!< "care-sign-newton" or "dare-sda-newton"
};

//! Checks shapes, finiteness, symmetry of Q and R and positive definiteness of R; a data error
//! naming the matrix, its size and what was expected, placed at `where`. Fills N with zeros if empty.
void validate(RiccatiProblem& p, const Where& where = {});

//! Solves the CARE. Throws rig::Error (exit 1) when there is no stabilizing solution:
//! (A, B) not stabilizable, or Hamiltonian eigenvalues on the imaginary axis.
RiccatiSolution care(RiccatiProblem p, const Where& where = {});

//! Solves the DARE. Throws rig::Error (exit 1) when there is no stabilizing solution:
//! (A, B) not stabilizable, or eigenvalues of the symplectic pencil on the unit circle.
RiccatiSolution dare(RiccatiProblem p, const Where& where = {});

//! The CARE residual A'X + XA - (XB + N) R^-1 (B'X + N') + Q.
Eigen::MatrixXd care_residual(const RiccatiProblem& p, const Eigen::MatrixXd& X);
//! The DARE residual A'XA - X - (A'XB + N)(R + B'XB)^-1(B'XA + N') + Q.
Eigen::MatrixXd dare_residual(const RiccatiProblem& p, const Eigen::MatrixXd& X);

//! Eigenvalues sorted by real part, then imaginary part (deterministic output).
Eigen::VectorXcd sorted_eigenvalues(const Eigen::MatrixXd& M);

} // namespace rig::control
