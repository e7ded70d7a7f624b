// The steering real drives need: flip rule, hip range, hold on stop, ICR, desaturation, rates.
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <doctest/doctest.h>

#include "model_fixture.hpp"
#include "rig/kin/steering.hpp"
#include "support/seed.hpp"

using namespace rig::kin;
constexpr double pi = std::numbers::pi;

namespace {

// random twist sequences: smooth drifts, sudden jumps, reversals and stops mixed
struct TwistSource {
  std::mt19937_64 rng;
  Twist current;
  explicit TwistSource(std::uint64_t seed) : rng(seed) {}
  Twist next() {
    std::uniform_real_distribution<double> u(-1, 1);
    std::uniform_int_distribution<int> kind(0, 9);
    switch (kind(rng)) {
      case 0: current = {u(rng), u(rng), 2 * u(rng)}; break;                  // jump
      case 1: current = {-current.v, -current.vn, -current.omega}; break;     // reverse
      case 2: current = {0, 0, 0}; break;                                      // stop
      default: current = {current.v + 0.05 * u(rng), current.vn + 0.05 * u(rng), current.omega + 0.1 * u(rng)};
    }
    return current;
  }
};

// is the hip angle of `dir` (or dir + pi) within pi/2 of `from` outside the range?
bool near_choice_out_of_range(const Model& m, double from, double dir) {
  for (int k = -3; k <= 3; ++k)
    for (const double d : {dir, dir + pi}) {
      const double a = d + 2 * pi * k;
      if (std::fabs(a - from) <= pi / 2 + 1e-9 && a >= m.steer_min_rad && a <= m.steer_max_rad) return false;
    }
  return true;
}

} // namespace

TEST_CASE("flip rule: no hip moves more than pi/2 in a step over random twist sequences") {
  Model m = rig::kin::test::table6_model();
  // a hip without stops: the rule alone decides
  m.steer_min_rad = -40 * pi;
  m.steer_max_rad = 40 * pi;
  SteerState state;
  TwistSource src(rig::test::seed());
  const std::size_t n = rig::test::cases(20000);
  double largest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto before = state.steer_rad;
    const SteerCommand cmd = steer(m, {}, state, src.next(), std::nullopt);
    for (std::size_t l = 0; l < leg_count; ++l) largest = std::max(largest, std::fabs(cmd.steer_rad[l] - before[l]));
  }
  INFO("seed ", rig::test::seed());
  CHECK(largest <= pi / 2 + 1e-9);
  CHECK(largest > 1.0); // the sequences did ask for big turns
}

TEST_CASE("flip rule with the hip's stops: in range always, past pi/2 only where a stop forces it") {
  const Model m = rig::kin::test::table6_model(); // range [-pi, pi]
  SteerState state;
  TwistSource src(rig::test::seed() + 1);
  const std::size_t n = rig::test::cases(20000);
  std::size_t forced = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto before = state.steer_rad;
    const Twist tw = src.next();
    const SteerCommand cmd = steer(m, {}, state, tw, std::nullopt);
    const auto v = leg_velocities(m, cmd.twist, {0, 0});
    for (std::size_t l = 0; l < leg_count; ++l) {
      CAPTURE(i);
      CAPTURE(l);
      CHECK(cmd.steer_rad[l] >= m.steer_min_rad);
      CHECK(cmd.steer_rad[l] <= m.steer_max_rad);
      if (std::fabs(cmd.steer_rad[l] - before[l]) > pi / 2 + 1e-9) {
        ++forced;
        CHECK(near_choice_out_of_range(m, before[l], std::atan2(v[l].y(), v[l].x())));
      }
      // the command still drives the wheel along its contact velocity
      if (v[l].norm() > 1e-6) {
        CHECK(cmd.wheel_mps[l] * std::cos(cmd.steer_rad[l]) == doctest::Approx(v[l].x()).epsilon(1e-9));
        CHECK(cmd.wheel_mps[l] * std::sin(cmd.steer_rad[l]) == doctest::Approx(v[l].y()).epsilon(1e-9));
      }
    }
  }
  MESSAGE("moves past pi/2 forced by a hip stop: ", forced, " of ", n * leg_count);
}

TEST_CASE("one decision for the whole robot: a 90 degree turn of every leg goes the same way") {
  // from straight ahead to sideways every leg turns exactly 90 deg either way; a per-wheel choice
  // left to rounding could split the legs, the robot-wide one keeps every wheel forward
  const Model m = rig::kin::test::table6_model();
  for (const double vn : {0.4, -0.4}) {
    SteerState state;
    steer(m, {}, state, {0.4, 0, 0}, std::nullopt);
    const SteerCommand cmd = steer(m, {}, state, {0, vn, 0}, std::nullopt);
    for (std::size_t l = 0; l < leg_count; ++l) {
      CHECK(cmd.steer_rad[l] == doctest::Approx(std::copysign(pi / 2, vn)));
      CHECK(cmd.wheel_mps[l] == doctest::Approx(0.4));
    }
  }
}

TEST_CASE("reversing the twist reverses the wheels instead of turning the hips") {
  const Model m = rig::kin::test::table6_model();
  SteerState state;
  const SteerCommand go = steer(m, {}, state, {0.3, 0.1, 0.2}, std::nullopt);
  const SteerCommand back = steer(m, {}, state, {-0.3, -0.1, -0.2}, std::nullopt);
  for (std::size_t l = 0; l < leg_count; ++l) {
    CHECK(back.steer_rad[l] == doctest::Approx(go.steer_rad[l]));
    CHECK(back.wheel_mps[l] == doctest::Approx(-go.wheel_mps[l]));
  }
}

TEST_CASE("a stop holds the hip angles") {
  const Model m = rig::kin::test::table6_model();
  SteerState state;
  TwistSource src(rig::test::seed() + 2);
  for (int i = 0; i < 500; ++i) {
    const Twist tw = src.next();
    if (tw.v == 0 && tw.vn == 0 && tw.omega == 0) continue;
    const SteerCommand moving = steer(m, {}, state, tw, std::nullopt);
    const SteerCommand stopped = steer(m, {}, state, {0, 0, 0}, std::nullopt);
    for (std::size_t l = 0; l < leg_count; ++l) {
      CHECK(stopped.steer_rad[l] == moving.steer_rad[l]);
      CHECK(stopped.wheel_mps[l] == 0);
      CHECK_FALSE(stopped.at_icr[l]);
    }
  }
}

TEST_CASE("a leg at the instantaneous centre of rotation is flagged and holds its angle") {
  const Model m = rig::kin::test::table6_model();
  SteerState state;
  steer(m, {}, state, {0.2, 0.2, 0}, std::nullopt); // every hip at 45 deg
  SteerOptions about_leg2;
  about_leg2.centre = m.p_leg_body[2];
  const SteerCommand cmd = steer(m, about_leg2, state, {0, 0, 0.5}, std::nullopt);
  CHECK(cmd.at_icr[2]);
  CHECK(cmd.steer_rad[2] == doctest::Approx(pi / 4));
  CHECK(cmd.wheel_mps[2] == 0);
  for (const std::size_t l : {0u, 1u, 3u}) {
    CHECK_FALSE(cmd.at_icr[l]);
    CHECK(std::fabs(cmd.wheel_mps[l]) > 0.1);
  }
}

TEST_CASE("a desaturated twist is parallel to the one asked and puts the fastest wheel at the limit") {
  const Model m = rig::kin::test::table6_model();
  std::mt19937_64 rng(rig::test::seed() + 3);
  std::uniform_real_distribution<double> u(-4, 4);
  for (int i = 0; i < 2000; ++i) {
    SteerState state;
    const Twist asked{u(rng), u(rng), u(rng)};
    const SteerCommand cmd = steer(m, {}, state, asked, std::nullopt);
    const Eigen::Vector3d a(asked.v, asked.vn, asked.omega), g(cmd.twist.v, cmd.twist.vn, cmd.twist.omega);
    // parallel and in the same sense: g = scale a
    CHECK((g - cmd.scale * a).norm() <= 1e-15 * a.norm());
    CHECK(a.cross(g).norm() <= 1e-12 * a.squaredNorm());
    double fastest = 0;
    for (const double w : cmd.wheel_mps) fastest = std::max(fastest, std::fabs(w));
    if (cmd.scale < 1) {
      CHECK(fastest == doctest::Approx(m.wheel_max_speed_mps).epsilon(1e-12));
    } else {
      CHECK(fastest <= m.wheel_max_speed_mps);
    }
  }
}

TEST_CASE("steering rates above the hip's limit are flagged") {
  const Model m = rig::kin::test::table6_model(); // 3 rad/s
  SteerState state;
  steer(m, {}, state, {0.3, 0, 0}, 0.0);
  // a 90 deg turn in 0.1 s is 15.7 rad/s; in 1 s it is 1.57 rad/s
  const SteerCommand fast = steer(m, {}, state, {0, 0.3, 0}, 0.1);
  for (const bool f : fast.over_rate) CHECK(f);
  const SteerCommand slow = steer(m, {}, state, {0.3, 0, 0}, 1.1);
  for (const bool f : slow.over_rate) CHECK_FALSE(f);
  // without time there is no rate
  SteerState untimed;
  const SteerCommand none = steer(m, {}, untimed, {0, 0.3, 0}, std::nullopt);
  for (const bool f : none.over_rate) CHECK_FALSE(f);
}
