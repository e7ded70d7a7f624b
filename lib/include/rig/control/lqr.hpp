#pragma once
// LQR and LQI design, continuous and discrete, Bryson's rule and single-input pole placement.
#include <Eigen/Core>

#include "rig/control/riccati.hpp"

namespace rig::control {

//! Continuous LQR: minimizes int x'Qx + u'Ru + 2x'Nu; u = -K x (as MATLAB/Octave lqr).
//! Refuses an LQR cost [Q N; N' R] that is not positive semidefinite (exit 65); a bare CARE/DARE
//! may have an indefinite Q, a design may not.
void require_semidefinite_cost(const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, const Eigen::MatrixXd& N,
                               const Where& where = {});

RiccatiSolution lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                    const Eigen::MatrixXd& N = {});
//! Discrete LQR: minimizes sum x'Qx + u'Ru + 2x'Nu; u[k] = -K x[k] (as dlqr).
RiccatiSolution dlqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                     const Eigen::MatrixXd& N = {});

//! The cost of a continuous plant sampled by ZOH over dt_s (Van Loan; as MATLAB lqrd):
//! Ad, Bd and the equivalent discrete weights Qd, Rd, Nd.
struct DiscreteCost {
  Eigen::MatrixXd Ad, Bd, Qd, Rd, Nd;
};
DiscreteCost discretize_cost(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                             const Eigen::MatrixXd& R, const Eigen::MatrixXd& N, double dt_s);
//! Discrete design of a continuous plant and cost (as MATLAB lqrd).
RiccatiSolution lqrd(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                     const Eigen::MatrixXd& N, double dt_s);

//! The integral augmentation of the outputs C (p x n), Appendix A lines 251-255 of the thesis:
//! continuous A_ext = [A 0; -C 0], B_ext = [B; 0] (dz/dt = r - C x); discrete (dt_s > 0)
//! A_ext = [Ad 0; -dt C I], B_ext = [Bd; 0] (z[k+1] = z[k] + dt (r - C x[k]), as MATLAB lqi).
struct Augmented {
  Eigen::MatrixXd A, B;
};
Augmented integral_augment(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C, double dt_s = 0.0);

//! Bryson's rule: Q = diag(1/max_error^2), R = diag(1/max_input^2); data error for a
//! non-positive or non-finite maximum, naming its index.
struct Weights {
  Eigen::MatrixXd Q, R;
};
Weights bryson(const Eigen::VectorXd& max_errors, const Eigen::VectorXd& max_inputs);

//! Single-input pole placement by Ackermann's formula: K (1 x n) so that eig(A - b K) are the
//! given poles (complex ones in conjugate pairs). Operation error when (A, b) is not controllable.
Eigen::MatrixXd place_ackermann(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b, const Eigen::VectorXcd& poles);

} // namespace rig::control
