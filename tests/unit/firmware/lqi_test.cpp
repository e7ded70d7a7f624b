// The LQI law u = -K_state (x - x_ref) - K_integral z, dz/dt = y_ref - y (thesis 4.2.4).
#include <cmath>

#include <doctest/doctest.h>

#include "airsat/lqi.hpp"

TEST_CASE("the law is linear in the error and integrates the output error") {
  rigfw::LqiGains<double> g;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 6; ++c) g.K_state[r][c] = 1.0 + r * 10 + c;
    for (int c = 0; c < 3; ++c) g.K_integral[r][c] = -0.5 * (r + 1) * (c + 1);
  }
  rigfw::LqiState<double> s;
  const double x[6] = {0.1, -0.2, 0.05, 0.0, 0.01, -0.02};
  const double ref[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  double u[3];
  rigfw::lqi_step(g, s, rigfw::planar_from_vector(x), rigfw::planar_from_vector(ref), 0.01, u);
  // zero integrator: only the state term
  for (int r = 0; r < 3; ++r) {
    double want = 0;
    for (int c = 0; c < 6; ++c) want -= g.K_state[r][c] * x[c];
    CHECK(u[r] == doctest::Approx(want));
  }
  CHECK(s.z[0] == doctest::Approx(-0.001));
  CHECK(s.z[1] == doctest::Approx(0.002));
  CHECK(s.z[2] == doctest::Approx(-0.0005));
  // at the reference only the integral acts
  rigfw::lqi_step(g, s, rigfw::planar_from_vector(ref), rigfw::planar_from_vector(ref), 0.01, u);
  for (int r = 0; r < 3; ++r) {
    double want = 0;
    const double z[3] = {-0.001, 0.002, -0.0005};
    for (int c = 0; c < 3; ++c) want -= g.K_integral[r][c] * z[c];
    CHECK(u[r] == doctest::Approx(want));
  }
  rigfw::lqi_reset(s);
  CHECK(s.z[0] == 0.0);
}

TEST_CASE("the named state meets the gain columns in the order x, y, theta, vx, vy, omega") {
  rigfw::LqiGains<double> g;
  for (int c = 0; c < 6; ++c) g.K_state[0][c] = -std::pow(10.0, c); // u0 = sum 10^c (x_c - ref_c)
  rigfw::LqiState<double> s;
  rigfw::PlanarState<double> x;
  x.x = 1;
  x.y = 2;
  x.theta = 3;
  x.vx = 4;
  x.vy = 5;
  x.omega = 6;
  double u[3];
  rigfw::lqi_step(g, s, x, rigfw::PlanarState<double>{}, 0.01, u);
  CHECK(u[0] == doctest::Approx(654321.0));
  // the integrator takes the first three: x, y, theta
  CHECK(s.z[0] == doctest::Approx(-0.01));
  CHECK(s.z[1] == doctest::Approx(-0.02));
  CHECK(s.z[2] == doctest::Approx(-0.03));
}
