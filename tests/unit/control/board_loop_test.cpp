// The loop a board runs when it reads a rate as a backward difference (rig/control/board_loop.hpp):
// without differences it is the design's loop; with one it is the law stepped on the ZOH plant.
#include <doctest/doctest.h>

#include <random>

#include <Eigen/Dense>

#include "rig/control/board_loop.hpp"
#include "rig/control/design.hpp"
#include "rig/control/zoh.hpp"
#include "rig/io/data.hpp"
#include "rig/io/json.hpp"

using namespace rig::control;

namespace {
Gains joint1(Design& d) {
  d = read_design(rig::io::load_json(rig::io::find_data("joint1-lqi", rig::io::DataKind::design).string()));
  return design_gains(d);
}
} // namespace

TEST_CASE("a board that measures every state runs the design's loop: its poles are the design's") {
  Design d;
  const Gains g = joint1(d);
  const Eigen::MatrixXd M = board_loop_matrix(d.plant.model.A, d.plant.model.B, d.C_integrated, g.K_state, g.K_integral, *d.dt_s, {});
  REQUIRE(M.rows() == 4);
  const Eigen::VectorXcd p = sorted_eigenvalues(M);
  for (Eigen::Index i = 0; i < p.size(); ++i) CHECK(std::abs(p(i) - g.solution.poles(i)) < 1e-12);
}

TEST_CASE("with omega_j read as the difference of theta_j, the loop matrix steps as the board's law on the ZOH plant") {
  Design d;
  const Gains g = joint1(d);
  const double T = *d.dt_s;
  const Eigen::MatrixXd M =
      board_loop_matrix(d.plant.model.A, d.plant.model.B, d.C_integrated, g.K_state, g.K_integral, T, {{1, 0}});
  REQUIRE(M.rows() == 5);
  const Discretized z = c2d_zoh(d.plant.model.A, d.plant.model.B, T);
  // from random states: the plant x, the integrator, the last theta_j read
  std::mt19937 rng(20261215);
  std::normal_distribution<double> n;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd x(3), xi(5);
    x << n(rng), n(rng), n(rng);
    double integral = n(rng), last = n(rng);
    xi << x, integral, last;
    for (int k = 0; k < 10; ++k) {
      // the board: the rate by the backward difference, u = -K_state x_hat - K_integral z
      Eigen::VectorXd x_hat = x;
      x_hat(1) = (x(0) - last) / T;
      const double u = -(g.K_state * x_hat)(0) - g.K_integral(0, 0) * integral;
      last = x(0);
      integral -= T * x(0);
      x = z.Ad * x + z.Bd * u;
      xi = M * xi;
      Eigen::VectorXd board(5);
      board << x, integral, last;
      CHECK((board - xi).norm() <= 1e-9 * (1 + board.norm()));
    }
  }
}
