// PBH controllability, stabilizability and detectability tests.
#include <doctest/doctest.h>

#include "rig/control/lti.hpp"

using namespace rig::control;

TEST_CASE("PBH: a double integrator is controllable by force, not by a zero input") {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  CHECK(controllable(A, B));
  CHECK(stabilizable(A, B, false));
  B << 1, 0; // pushes position only: the velocity mode (lambda = 0) is stuck
  CHECK_FALSE(controllable(A, B));
  CHECK_FALSE(stabilizable(A, B, false));
}

TEST_CASE("PBH: an uncontrollable but stable mode is stabilizable (continuous and discrete)") {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, -2;
  B << 1, 0;
  CHECK_FALSE(controllable(A, B));
  CHECK(stabilizable(A, B, false));
  const auto modes = uncontrollable_modes(A, B, false, true);
  REQUIRE(modes.size() == 1);
  CHECK(modes[0].eigenvalue.real() == doctest::Approx(-2));
  A << 0.5, 0, 0, 1.5; // discrete: the uncontrollable mode 1.5 is outside the unit circle
  B << 1, 0;
  CHECK_FALSE(stabilizable(A, B, true));
  B << 0, 1;
  CHECK(stabilizable(A, B, true));
}

TEST_CASE("PBH: detectability is stabilizability of the dual") {
  Eigen::MatrixXd A(2, 2), C(1, 2);
  A << 0, 1, 0, 0;
  C << 1, 0; // position measured: observable
  CHECK(detectable(A, C, false));
  C << 0, 1; // velocity only: position unobservable, lambda = 0
  CHECK_FALSE(detectable(A, C, false));
}

TEST_CASE("PBH: the Airsat LQI augmentation (9 states, defective A) is controllable") {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(9, 9), B = Eigen::MatrixXd::Zero(9, 3);
  A.block(0, 3, 3, 3).setIdentity();
  A.block(6, 0, 3, 3) = -Eigen::MatrixXd::Identity(3, 3);
  B(3, 0) = B(4, 1) = 0.1;
  B(5, 2) = 5;
  CHECK(controllable(A, B));
  B(5, 2) = 0; // no torque: heading and its integral cannot be moved
  CHECK_FALSE(controllable(A, B));
}
