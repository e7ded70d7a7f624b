// ZOH by the block matrix exponential against scipy's cont2discrete (fixtures/zoh_scipy.json).
#include <doctest/doctest.h>

#include "fixture.hpp"
#include "rig/control/zoh.hpp"
#include "rig/io/error.hpp"

TEST_CASE("c2d_zoh equals scipy cont2discrete(method='zoh') to 1e-13") {
  const auto fx = rig::test::fixture("zoh_scipy.json");
  REQUIRE(fx["cases"].size() == 3);
  for (const auto& c : fx["cases"]) {
    CAPTURE(c["name"].get<std::string>());
    const auto z = rig::control::c2d_zoh(rig::test::matrix(c["A"]), rig::test::matrix(c["B"]), c["dt"].get<double>());
    const Eigen::MatrixXd Ad = rig::test::matrix(c["Ad"]), Bd = rig::test::matrix(c["Bd"]);
    CHECK((z.Ad - Ad).cwiseAbs().maxCoeff() <= 1e-13 * std::max(1.0, Ad.cwiseAbs().maxCoeff()));
    CHECK((z.Bd - Bd).cwiseAbs().maxCoeff() <= 1e-13 * std::max(1.0, Bd.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("c2d_zoh of a double integrator is exact: Ad = [1 h; 0 1], Bd = [h^2/2; h]") {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const auto z = rig::control::c2d_zoh(A, B, 0.25);
  CHECK(z.Ad(0, 1) == doctest::Approx(0.25).epsilon(1e-15));
  CHECK(z.Ad(1, 0) == 0.0);
  CHECK(z.Bd(0, 0) == doctest::Approx(0.03125).epsilon(1e-15));
  CHECK(z.Bd(1, 0) == doctest::Approx(0.25).epsilon(1e-15));
}

TEST_CASE("c2d_zoh rejects bad input with data errors") {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2, 3), B = Eigen::MatrixXd::Zero(2, 1);
  CHECK_THROWS_WITH_AS(rig::control::c2d_zoh(A, B, 0.1), doctest::Contains("square"), rig::Error);
  CHECK_THROWS_WITH_AS(rig::control::c2d_zoh(Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Zero(3, 1), 0.1),
                       doctest::Contains("expected 2 rows"), rig::Error);
  CHECK_THROWS_WITH_AS(rig::control::c2d_zoh(Eigen::MatrixXd::Zero(2, 2), B, -1), doctest::Contains("positive"), rig::Error);
}
