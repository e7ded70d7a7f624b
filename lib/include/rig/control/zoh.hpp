#pragma once
// Zero-order-hold discretization by the block matrix exponential.
#include <Eigen/Core>

namespace rig::control {

//! Ad, Bd of x[k+1] = Ad x[k] + Bd u[k] for dx/dt = A x + B u held over dt_s.
struct Discretized {
  Eigen::MatrixXd Ad, Bd;
};

//! expm([A B; 0 0] dt) = [Ad Bd; 0 I] (as scipy cont2discrete 'zoh' and MATLAB c2d).
//! Data error (exit 65) for a non-square A, mismatched B, non-finite entries or dt <= 0.
Discretized c2d_zoh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt_s);

} // namespace rig::control
