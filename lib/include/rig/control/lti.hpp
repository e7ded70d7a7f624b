#pragma once
// Linear time-invariant models and their structural tests (PBH: Popov-Belevitch-Hautus).
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace rig::control {

//! dx/dt = A x + B u (continuous, dt empty) or x[k+1] = A x[k] + B u[k] (dt in seconds); y = C x + D u.
struct StateSpace {
  Eigen::MatrixXd A, B, C, D;
  std::optional<double> dt_s;          //!< sample period; empty for continuous time
  std::vector<std::string> states, inputs, outputs; //!< names, may be empty
};

//! A mode of A that (A, B) cannot move: the eigenvalue and the PBH margin
//! sigma_min([A - lambda I, B]) / ||[A, B]||.
struct UncontrollableMode {
  std::complex<double> eigenvalue;
  double margin;
};

//! Eigenvalues of A whose PBH rank test fails, among all (all = true) or only the unstable
//! ones (Re >= 0 in continuous time, |lambda| >= 1 in discrete time). Rank-revealing: the
//! smallest singular value of [A - lambda I, B] against `tol` times ||[A, B]||_2.
std::vector<UncontrollableMode> uncontrollable_modes(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, bool discrete,
                                                     bool all, double tol = 1e-11);

//! (A, B) is controllable: no mode fails the PBH test.
bool controllable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double tol = 1e-11);
//! (A, B) is stabilizable: no unstable mode fails the PBH test.
bool stabilizable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, bool discrete, double tol = 1e-11);
//! (C, A) is detectable: (A', C') is stabilizable.
bool detectable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, bool discrete, double tol = 1e-11);

} // namespace rig::control
