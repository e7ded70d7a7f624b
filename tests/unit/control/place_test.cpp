// Single-input pole placement by Ackermann's formula.
#include <Eigen/Eigenvalues>
#include <doctest/doctest.h>

#include "rig/control/lqr.hpp"
#include "rig/control/riccati.hpp"
#include "rig/io/error.hpp"

using namespace rig::control;

TEST_CASE("Ackermann places real and complex poles of a 3-state chain") {
  Eigen::MatrixXd A(3, 3), b(3, 1);
  A << 0, 1, 0, 0, 0, 1, -1, -2, -3;
  b << 0, 0, 1;
  Eigen::VectorXcd p(3);
  p << std::complex<double>(-2, 1), std::complex<double>(-2, -1), -5;
  const Eigen::MatrixXd K = place_ackermann(A, b, p);
  const Eigen::VectorXcd got = sorted_eigenvalues(A - b * K);
  CHECK(got(0).real() == doctest::Approx(-5));
  CHECK(got(1).real() == doctest::Approx(-2));
  CHECK(got(1).imag() == doctest::Approx(-1));
  CHECK(got(2).imag() == doctest::Approx(1));
  // companion form: K is the difference of the characteristic coefficients
  // (s+5)(s^2+4s+5) = s^3 + 9 s^2 + 25 s + 25 against s^3 + 3 s^2 + 2 s + 1
  CHECK(K(0, 0) == doctest::Approx(24));
  CHECK(K(0, 1) == doctest::Approx(23));
  CHECK(K(0, 2) == doctest::Approx(6));
}

TEST_CASE("Ackermann refuses an uncontrollable pair and unpaired complex poles") {
  Eigen::MatrixXd A(2, 2), b(2, 1);
  A << 1, 0, 0, 2;
  b << 1, 0;
  Eigen::VectorXcd p(2);
  p << -1, -2;
  CHECK_THROWS_WITH_AS(place_ackermann(A, b, p), doctest::Contains("not controllable"), rig::Error);
  b << 1, 1;
  p << std::complex<double>(-1, 1), -2;
  CHECK_THROWS_WITH_AS(place_ackermann(A, b, p), doctest::Contains("conjugate"), rig::Error);
}
