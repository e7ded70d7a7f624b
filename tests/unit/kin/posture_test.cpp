// Posture <-> joint angles: two-link IK then FK round trip, reach and joint range errors.
#include <cmath>
#include <random>
#include <string>

#include <doctest/doctest.h>

#include "model_fixture.hpp"
#include "rig/io/error.hpp"
#include "rig/kin/posture.hpp"
#include "support/seed.hpp"

using namespace rig::kin;

namespace {
std::string error_of(const Model& m, const Posture& p) {
  try {
    posture_to_joints(m, p);
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::data);
    return e.message();
  }
  return {};
}
} // namespace

TEST_CASE("level posture: legs straight at full height, and the knee bends below it") {
  const Model m = rig::kin::test::table6_model();
  // full height: hip plane = r + joint1 offset + link1 + link2 = 0.05 + 0.05 + 0.165 + 0.160
  const auto straight = posture_to_joints(m, {0.425, 0, 0});
  for (const auto& j : straight) {
    CHECK(j.theta1_rad == doctest::Approx(0).epsilon(1e-6));
    CHECK(j.theta2_rad == doctest::Approx(0).epsilon(1e-6));
  }
  // lower: the wheel axle stays on the hip axis, the knee bends to negative theta2
  const auto bent = posture_to_joints(m, {0.3, 0, 0});
  for (const auto& j : bent) {
    CHECK(j.theta2_rad < 0);
    const double u = m.link1_m * std::sin(j.theta1_rad) + m.link2_m * std::sin(j.theta1_rad + j.theta2_rad);
    const double down = m.link1_m * std::cos(j.theta1_rad) + m.link2_m * std::cos(j.theta1_rad + j.theta2_rad);
    CHECK(u == doctest::Approx(0).epsilon(1e-15));
    CHECK(down == doctest::Approx(0.3 - 0.05 - 0.05));
  }
}

TEST_CASE("pitch nose-down lengthens the rear legs, roll left-up lengthens the left legs") {
  const Model m = rig::kin::test::table6_model();
  const auto s = axle_depths(m, {0.3, 0, 0.1});
  CHECK(s[2] > s[1]);
  CHECK(s[3] > s[0]);
  const auto r = axle_depths(m, {0.3, 0.1, 0});
  CHECK(r[1] > r[0]); // leg 1 at y = +b
  CHECK(r[2] > r[3]);
}

TEST_CASE("posture round trip IK then FK to 1e-12 inside the reachable set") {
  const Model m = rig::kin::test::table6_model();
  std::mt19937_64 rng(rig::test::seed());
  std::uniform_real_distribution<double> uz(0.24, 0.42), ua(-0.15, 0.15);
  const std::size_t n = rig::test::cases(20000);
  std::size_t reached = 0;
  double worst = 0, worst_residual = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Posture p{uz(rng), ua(rng), ua(rng)};
    std::array<LegJoints, leg_count> joints;
    try {
      joints = posture_to_joints(m, p);
    } catch (const rig::Error&) {
      continue; // outside the reachable set
    }
    ++reached;
    double residual = 1;
    const Posture back = joints_to_posture(m, joints, residual);
    worst = std::max({worst, std::fabs(back.z_m - p.z_m), std::fabs(back.roll_rad - p.roll_rad), std::fabs(back.pitch_rad - p.pitch_rad)});
    worst_residual = std::max(worst_residual, residual);
  }
  INFO("seed ", rig::test::seed(), ", reached ", reached, " of ", n);
  CHECK(reached > n / 2);
  CHECK(worst < 1e-12);
  CHECK(worst_residual < 1e-12);
}

TEST_CASE("a pose out of reach is rejected, naming the leg and by how much") {
  const Model m = rig::kin::test::table6_model();
  // level at 0.6 m: each axle 0.6 - 0.05 - 0.05 = 0.5 m from joint 1, 0.175 m beyond 0.325 m
  const std::string high = error_of(m, {0.6, 0, 0});
  CHECK(high.find("leg 0 cannot reach the ground") != std::string::npos);
  CHECK(high.find("0.175 m beyond") != std::string::npos);
  // nose down at the top: only the rear legs (2 and 3) fall short
  const std::string pitched = error_of(m, {0.42, 0, 0.05});
  CHECK(pitched.find("leg 2 cannot reach") != std::string::npos);
  // too low: folded past the knee's range
  const std::string low = error_of(m, {0.2, 0, 0});
  CHECK(low.find("leg 0: theta") != std::string::npos);
  CHECK(low.find("by") != std::string::npos);
  // a model leg whose links cannot fold to the axle at all
  Model unequal = m;
  unequal.link2_m = 0.05;
  const std::string fold = error_of(unequal, {0.15, 0, 0});
  CHECK(fold.find("cannot fold that far") != std::string::npos);
  // attitude beyond a quarter turn
  CHECK(error_of(m, {0.3, 2.0, 0}).find("roll") != std::string::npos);
}

TEST_CASE("joints to posture reports a residual when the wheels cannot all touch") {
  const Model m = rig::kin::test::table6_model();
  auto joints = posture_to_joints(m, {0.32, 0.05, -0.03});
  joints[1].theta2_rad -= 0.2; // leg 1 folds: its wheel lifts off the plane the others define
  double residual = 0;
  joints_to_posture(m, joints, residual);
  CHECK(residual > 1e-3);
}
