#pragma once
// Lyapunov and Stein equations by the Bartels-Stewart method on a complex Schur form; used by
// the Newton refinement steps of the Riccati solvers.
#include <Eigen/Core>

namespace rig::control {

//! Solves A'Y + YA = C for Y (C symmetric gives Y symmetric). A must have no two eigenvalues
//! with l_i + conj(l_j) = 0; returns false when a divisor is that close to zero.
bool solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, Eigen::MatrixXd& Y);

//! Solves A'YA - Y = C for Y. Returns false when some conj(l_i) l_j is that close to 1.
bool solve_stein(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, Eigen::MatrixXd& Y);

} // namespace rig::control
