// Lyapunov and Stein solvers on seeded random stable matrices.
#include <random>

#include <Eigen/Eigenvalues>
#include <doctest/doctest.h>
#include "support/seed.hpp"

#include "rig/control/lyapunov.hpp"

namespace {
Eigen::MatrixXd random(std::mt19937_64& rng, Eigen::Index r, Eigen::Index c) {
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXd m(r, c);
  for (Eigen::Index i = 0; i < r; ++i)
    for (Eigen::Index j = 0; j < c; ++j) m(i, j) = n(rng);
  return m;
}
} // namespace

TEST_CASE("solve_lyapunov and solve_stein meet their equations on random stable A") {
  const auto seed = rig::test::seed();
  CAPTURE(seed);
  std::mt19937_64 rng(seed);
  for (std::size_t k = 0; k < rig::test::cases(40); ++k) {
    const Eigen::Index n = 1 + static_cast<Eigen::Index>(k % 12);
    Eigen::MatrixXd A = random(rng, n, n);
    const Eigen::MatrixXd C0 = random(rng, n, n), C = C0 + C0.transpose();
    // shift A into the left half plane for the Lyapunov equation
    const double shift = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues().real().maxCoeff() + 0.5;
    const Eigen::MatrixXd Ac = A - shift * Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd Y;
    REQUIRE(rig::control::solve_lyapunov(Ac, C, Y));
    CHECK((Ac.transpose() * Y + Y * Ac - C).norm() <= 1e-12 * (C.norm() + Ac.norm() * Y.norm()));
    CHECK((Y - Y.transpose()).norm() <= 1e-12 * Y.norm());
    // scale A inside the unit circle for the Stein equation
    const double rho = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues().cwiseAbs().maxCoeff();
    const Eigen::MatrixXd Ad = A * (0.9 / rho);
    REQUIRE(rig::control::solve_stein(Ad, C, Y));
    CHECK((Ad.transpose() * Y * Ad - Y - C).norm() <= 1e-12 * (C.norm() + (1 + Ad.norm() * Ad.norm()) * Y.norm()));
  }
}

TEST_CASE("solve_lyapunov refuses A with eigenvalues l, -l (no unique solution)") {
  Eigen::MatrixXd A(2, 2);
  A << 1, 0, 0, -1;
  Eigen::MatrixXd Y;
  CHECK_FALSE(rig::control::solve_lyapunov(A, Eigen::MatrixXd::Identity(2, 2), Y));
}
