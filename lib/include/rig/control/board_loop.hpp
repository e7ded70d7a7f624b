#pragma once
// The loop a board closes with a discrete LQI when it does not measure every state of the design:
// a state it reads as the backward difference over the period of a measured one,
//   x_hat_i[k] = (x_j[k] - x_j[k-1]) / dt,
// holds the last reading x_j[k-1] as one more state. On the ZOH plant with the board's integrator
// z[k+1] = z[k] + dt (r - C_int x[k]) and law u[k] = -K_state x_hat[k] - K_integral z[k], the loop's
// state is (x, z, the held readings) and its matrix (at r = 0)
//   [ Ad - Bd L_x   -Bd K_integral   -Bd L_m ]
//   [ -dt C_int      I                0      ]
//   [ S              0                0      ]
// where L_x is K_state with the differenced state's column moved, over dt, onto the measured one,
// L_m that column over -dt on the held reading, and S selects the measured states. Its eigenvalues
// are the poles of the loop that runs; the design's poles are those of A - B K on the true states.
#include <vector>

#include <Eigen/Core>

namespace rig::control {

//! A state the board reads as the backward difference over the period of another (by index).
struct DifferencedState {
  Eigen::Index state = 0; //!< the state the law weighs, not measured
  Eigen::Index of = 0;    //!< the measured state it is the difference of
};

//! The loop matrix above, of size n + p + (distinct measured states differenced). `A`, `B` the
//! continuous plant (n states), `C_integrated` p x n, gains as the board runs them, `dt_s` > 0.
Eigen::MatrixXd board_loop_matrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C_integrated,
                                  const Eigen::MatrixXd& K_state, const Eigen::MatrixXd& K_integral, double dt_s,
                                  const std::vector<DifferencedState>& differenced);

} // namespace rig::control
