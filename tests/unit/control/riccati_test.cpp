// CARE/DARE: bad input, refusals, the cross term, and seeded random problems.
#include <random>

#include <Eigen/Eigenvalues>
#include <doctest/doctest.h>
#include "support/seed.hpp"

#include "rig/control/lqr.hpp"
#include "rig/control/riccati.hpp"

using namespace rig::control;

namespace {
Eigen::MatrixXd random(std::mt19937_64& rng, Eigen::Index r, Eigen::Index c) {
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXd m(r, c);
  for (Eigen::Index i = 0; i < r; ++i)
    for (Eigen::Index j = 0; j < c; ++j) m(i, j) = n(rng);
  return m;
}
RiccatiProblem double_integrator() {
  RiccatiProblem p;
  p.A = Eigen::MatrixXd(2, 2);
  p.A << 0, 1, 0, 0;
  p.B = Eigen::MatrixXd(2, 1);
  p.B << 0, 1;
  p.Q = Eigen::MatrixXd::Identity(2, 2);
  p.R = Eigen::MatrixXd::Identity(1, 1);
  return p;
}
rig::Exit code_of(const RiccatiProblem& p, bool discrete) {
  try {
    (void)(discrete ? dare(p) : care(p));
  } catch (const rig::Error& e) {
    return e.code();
  }
  return rig::Exit::ok;
}
} // namespace

TEST_CASE("CARE of a double integrator: X = [sqrt3 1; 1 sqrt3], K = [1 sqrt3]") {
  const RiccatiSolution s = care(double_integrator());
  CHECK(s.X(0, 0) == doctest::Approx(std::sqrt(3.0)).epsilon(1e-15));
  CHECK(s.X(0, 1) == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(s.K(0, 1) == doctest::Approx(std::sqrt(3.0)).epsilon(1e-15));
  CHECK(s.residual < 1e-15);
  CHECK(s.method == "care-sign-newton");
}

TEST_CASE("bad input is a data error (65) naming the matrix; no stabilizing solution is exit 1") {
  RiccatiProblem p = double_integrator();
  p.A = Eigen::MatrixXd::Zero(2, 3);
  CHECK_THROWS_WITH_AS(care(p), doctest::Contains("A is 2 x 3: expected a square matrix"), rig::Error);
  p = double_integrator();
  p.B = Eigen::MatrixXd::Zero(3, 1);
  CHECK_THROWS_WITH_AS(care(p), doctest::Contains("B is 3 x 1"), rig::Error);
  p = double_integrator();
  p.R = Eigen::MatrixXd(2, 2);
  p.R << 1, 0.5, 0.4, 1;
  p.B = Eigen::MatrixXd::Identity(2, 2);
  CHECK_THROWS_WITH_AS(care(p), doctest::Contains("R is not symmetric"), rig::Error);
  p.R << 1, 2, 2, 1;
  CHECK_THROWS_WITH_AS(dare(p), doctest::Contains("R is not positive definite"), rig::Error);
  p = double_integrator();
  p.Q(1, 1) = std::nan("");
  CHECK_THROWS_WITH_AS(care(p), doctest::Contains("Q[1][1] is nan"), rig::Error);
  CHECK(code_of(p, false) == rig::Exit::data);
  // not stabilizable: the force moves position only
  p = double_integrator();
  p.B << 1, 0;
  CHECK(code_of(p, false) == rig::Exit::failed);
  CHECK_THROWS_WITH_AS(care(p), doctest::Contains("not stabilizable"), rig::Error);
  // Hamiltonian eigenvalues on the imaginary axis: an undamped oscillator, Q = 0, is
  // stabilizable but its modes at +-i are unobservable in the cost
  p.A << 0, 1, -1, 0;
  p.B << 0, 1;
  p.Q.setZero();
  CHECK(code_of(p, false) == rig::Exit::failed);
  // the discrete counterpart: a rotation (|z| = 1) unobserved by Q = 0
  p.A << 0.6, -0.8, 0.8, 0.6;
  CHECK(code_of(p, true) == rig::Exit::failed);
}

TEST_CASE("the cross term N: CARE and DARE equal the problems with N folded into A and Q") {
  std::mt19937_64 rng(rig::test::seed());
  const Eigen::Index n = 4, m = 2;
  RiccatiProblem p{random(rng, n, n), random(rng, n, m), Eigen::MatrixXd::Identity(n, n) * 10, Eigen::MatrixXd::Identity(m, m),
                   random(rng, n, m) * 0.3};
  const RiccatiSolution s = care(p);
  CHECK(care_residual(p, s.X).norm() <= 1e-12 * s.X.norm());
  RiccatiProblem f{p.A - p.B * p.N.transpose(), p.B, p.Q - p.N * p.N.transpose(), p.R, {}};
  CHECK((care(f).X - s.X).norm() <= 1e-12 * s.X.norm());
  p.A *= 0.3;
  const RiccatiSolution d = dare(p);
  CHECK(dare_residual(p, d.X).norm() <= 1e-12 * d.X.norm());
}

TEST_CASE("random stabilizable problems: stabilizing X, small residual, CARE and DARE") {
  const auto seed = rig::test::seed();
  CAPTURE(seed);
  std::mt19937_64 rng(seed + 1);
  for (std::size_t k = 0; k < rig::test::cases(30); ++k) {
    const Eigen::Index n = 1 + static_cast<Eigen::Index>(k % 10), m = 1 + static_cast<Eigen::Index>(k % 3);
    const Eigen::MatrixXd Cq = random(rng, n, n), Cr = random(rng, m, m);
    RiccatiProblem p{random(rng, n, n), random(rng, n, m), Cq * Cq.transpose() + 1e-3 * Eigen::MatrixXd::Identity(n, n),
                     Cr * Cr.transpose() + 0.1 * Eigen::MatrixXd::Identity(m, m), {}};
    const RiccatiSolution c = care(p);
    CHECK(c.residual < 1e-14);
    CHECK(c.poles.real().maxCoeff() < 0);
    CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(c.X).eigenvalues().minCoeff() > 0);
    const RiccatiSolution d = dare(p);
    CHECK(d.residual < 1e-14);
    CHECK(d.poles.cwiseAbs().maxCoeff() < 1);
  }
}
