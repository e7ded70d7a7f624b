// The spring joint with Coulomb friction against closed forms: without friction the linear
// free response; with it, each swing is that response about an equilibrium offset by f_c / k.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "rig/sim/joint_plant.hpp"
#include "support/seed.hpp"

using rig::sim::JointModel;
using rig::sim::JointPlant;
using rig::sim::JointState;

namespace {

JointModel rig_model(double friction_Nm) {
  JointModel m;
  m.stiffness_Nm_per_rad = 11.5;
  m.damping_Nms_per_rad = 0.21;
  m.friction_Nm = friction_Nm;
  m.link_mass_kg = 0.4;
  m.radius_of_gyration_m = 0.1179;
  return m;
}

// the free response from theta0 at rest about the equilibrium e, at time t
double free_response(const JointModel& m, double theta0, double e, double t) {
  const double j = m.inertia_kgm2();
  const double wn = std::sqrt(m.stiffness_Nm_per_rad / j);
  const double zeta = m.damping_Nms_per_rad / (2 * std::sqrt(m.stiffness_Nm_per_rad * j));
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  return e + (theta0 - e) * std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
}

double energy(const JointModel& m, const JointState& s) {
  return 0.5 * m.inertia_kgm2() * s.rate_rad_s * s.rate_rad_s + 0.5 * m.stiffness_Nm_per_rad * s.angle_rad * s.angle_rad;
}

} // namespace

TEST_CASE("without friction the link follows the linear free response to 1e-9 rad") {
  const JointModel m = rig_model(0.0);
  const JointPlant p(m);
  JointState s;
  s.angle_rad = 0.5;
  double worst = 0;
  for (int k = 1; k <= 3000; ++k) {
    p.advance(s, 1e-4);
    worst = std::max(worst, std::abs(s.angle_rad - free_response(m, 0.5, 0.0, k * 1e-4)));
  }
  CHECK(worst < 1e-9);
  CHECK_FALSE(s.stuck);
}

TEST_CASE("with friction, a swing is the free response about f_c / k, and the link stops where that says") {
  const JointModel m = rig_model(0.024);
  const JointPlant p(m);
  const double e = m.friction_Nm / m.stiffness_Nm_per_rad; // moving down, friction pushes up
  const double j = m.inertia_kgm2();
  const double wn = std::sqrt(m.stiffness_Nm_per_rad / j);
  const double zeta = m.damping_Nms_per_rad / (2 * std::sqrt(m.stiffness_Nm_per_rad * j));
  const double half_period = M_PI / (wn * std::sqrt(1 - zeta * zeta));
  // the first swing from 0.5 rad, up to just before it turns
  JointState s;
  s.angle_rad = 0.5;
  for (int k = 1; k * 1e-4 < half_period - 1e-4; ++k) {
    p.advance(s, 1e-4);
    REQUIRE(std::abs(s.angle_rad - free_response(m, 0.5, e, k * 1e-4)) < 1e-9);
  }
  CHECK(s.stops == 0);
  // from 0.015 rad the swing ends within f_c / k of the rest, at e - (theta0 - e) e^(-zeta wn pi / wd),
  // and friction holds it there
  JointState small;
  small.angle_rad = 0.015;
  const double turn = e - (0.015 - e) * std::exp(-zeta * wn * half_period);
  REQUIRE(std::abs(turn) <= e);
  for (int k = 0; k < 1000; ++k) p.advance(small, 1e-4);
  CHECK(small.stuck);
  CHECK(small.stops == 1);
  CHECK(small.rate_rad_s == 0.0);
  CHECK(std::abs(small.angle_rad - turn) < 1e-12);
}

TEST_CASE("friction holds the link at rest within f_c / k of the spring's rest, and only there") {
  const JointModel m = rig_model(0.024);
  const JointPlant p(m);
  const double held = m.friction_Nm / m.stiffness_Nm_per_rad;
  JointState in;
  in.angle_rad = 0.99 * held;
  p.advance(in, 1e-3);
  CHECK(in.stuck);
  CHECK(in.angle_rad == 0.99 * held);
  CHECK(p.torques(in).friction_Nm == doctest::Approx(m.stiffness_Nm_per_rad * 0.99 * held));
  JointState out;
  out.angle_rad = -1.01 * held;
  p.advance(out, 1e-3);
  CHECK_FALSE(out.stuck);
  CHECK(out.rate_rad_s > 0);
  // a released link comes to rest, inside the band, in finite time
  JointState s;
  s.angle_rad = 0.5;
  for (int k = 0; k < 5000 && !s.stuck; ++k) p.advance(s, 1e-4);
  CHECK(s.stuck);
  CHECK(std::abs(s.angle_rad) <= held);
}

TEST_CASE("energy never grows, whatever the start and the step (seeded)") {
  const JointModel m = rig_model(0.024);
  const JointPlant p(m);
  std::mt19937_64 rng(rig::test::seed());
  std::uniform_real_distribution<double> angle(-1.5, 1.5), rate(-20, 20), step(1e-5, 2e-3);
  for (std::size_t c = 0; c < rig::test::cases(50); ++c) {
    JointState s;
    s.angle_rad = angle(rng);
    s.rate_rad_s = rate(rng);
    const double h = step(rng);
    INFO("seed ", rig::test::seed(), " case ", c, " angle ", s.angle_rad, " rate ", s.rate_rad_s, " step ", h);
    double e0 = energy(m, s);
    for (int k = 0; k < 400; ++k) {
      p.advance(s, h);
      const double e1 = energy(m, s);
      REQUIRE(e1 <= e0 * (1 + 1e-9) + 1e-15);
      e0 = e1;
    }
  }
}
