#pragma once
// Lyapunov and Stein equations by the Bartels-Stewart method on a real Schur form; used by
// the Newton refinement steps of the Riccati solvers.
#include <Eigen/Core>

namespace rig::control {

//! The real Schur form A = U T U', computed once and reused for many right-hand sides.
class SchurSolver {
 public:
  //! Factors A; ok() is false if the Schur iteration failed.
  explicit SchurSolver(const Eigen::MatrixXd& A);
  [[nodiscard]] bool ok() const { return ok_; }
  //! Solves A'Y + YA = C; false when some l_i + conj(l_j) is too close to zero.
  bool lyapunov(const Eigen::MatrixXd& C, Eigen::MatrixXd& Y) const;
  //! Solves A'YA - Y = C; false when some conj(l_i) l_j is too close to one.
  bool stein(const Eigen::MatrixXd& C, Eigen::MatrixXd& Y) const;
  //! The eigenvalues of A (the diagonal of T).
  [[nodiscard]] Eigen::VectorXcd eigenvalues() const;

 private:
  [[nodiscard]] Eigen::MatrixXd to_schur(const Eigen::MatrixXd& C) const;   // U' C U
  [[nodiscard]] Eigen::MatrixXd from_schur(const Eigen::MatrixXd& Yt) const; // U Yt U'
  Eigen::MatrixXd T_, U_;
  bool ok_ = false;
};

//! Solves A'Y + YA = C for Y (C symmetric gives Y symmetric). A must have no two eigenvalues
//! with l_i + conj(l_j) = 0; returns false when a divisor is that close to zero.
bool solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, Eigen::MatrixXd& Y);

//! Solves A'YA - Y = C for Y. Returns false when some conj(l_i) l_j is that close to 1.
bool solve_stein(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, Eigen::MatrixXd& Y);

} // namespace rig::control
