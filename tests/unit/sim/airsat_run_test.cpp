// The thesis's runs: the thesis sine case, the 30-degree rotation, chapter 7's limit
// cycle and its cut-off, and the convergence of the PWM-edge integration.
#include <doctest/doctest.h>

#include <algorithm>
#include <numbers>
#include <cmath>

#include "run_helpers.hpp"

using rig::test::run_sim;

namespace {

double peak_abs(const rig::test::SimResult& r, const std::string& col, double t0, double t1) {
  const auto& t = r.col("t");
  const auto& v = r.col(col);
  double p = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0 && t[i] < t1) p = std::max(p, std::abs(v[i]));
  return p;
}

} // namespace

TEST_CASE("thesis sine case (4.2.5): position error under 5 mm, motor under 12 V and 2 x 55 mN m") {
  const auto r = run_sim(rig::test::thesis_gains(), rig::test::thesis_sine_ref(), rig::sim::Scenario{});
  CHECK(r.summary.running_s == doctest::Approx(100.0).epsilon(1e-3));
  CHECK(r.summary.max_position_error_m < 0.005);
  CHECK(r.summary.max_motor_voltage_V < 12.0);
  CHECK(r.summary.motor_voltage_limited_steps == 0);
  CHECK(r.summary.max_motor_torque_Nm < 2 * 0.055);
  CHECK(r.summary.final_state == "idle");
  // the run did move along the sine: 2.5 m in x, y back near -0.9 m
  CHECK(r.col("x").back() == doctest::Approx(2.5).epsilon(0.01));
  CHECK(r.col("y").back() == doctest::Approx(-0.9006).epsilon(0.01));
  CHECK(r.summary.gas_used_kg > 0);
}

TEST_CASE("halving the physics step changes the sine trajectory by less than 1e-6 m") {
  const std::string ref = rig::test::thesis_sine_ref();
  // 1 ms vs 0.5 ms share most RK4 substeps (the motor's L/R bound makes both 0.5 ms where no PWM
  // edge splits a step); 0.25 vs 0.125 ms share none, so the second pair is the honest one
  for (const double dt : {1e-3, 2.5e-4}) {
    CAPTURE(dt);
    rig::sim::RunOptions a, b;
    a.dt_s = dt;
    b.dt_s = dt / 2;
    const auto ra = run_sim(rig::test::thesis_gains(), ref, rig::sim::Scenario{}, a);
    const auto rb = run_sim(rig::test::thesis_gains(), ref, rig::sim::Scenario{}, b);
    REQUIRE(ra.log.rows() == rb.log.rows());
    double worst = 0;
    for (std::size_t i = 0; i < ra.log.rows(); ++i)
      worst = std::max(worst, std::hypot(ra.col("x")[i] - rb.col("x")[i], ra.col("y")[i] - rb.col("y")[i]));
    CHECK(worst < 1e-6);
    // and the two runs did differ in their integration (not the same numbers by construction)
    CHECK(worst > 0);
  }
}

TEST_CASE("30-degree rotation (7.2.1, Table 7.1 gains, the thesis's model driver): within 1 degree") {
  rig::sim::Scenario sc = rig::sim::load_scenario("chapter4-model");
  const auto r = run_sim(rig::test::table71_gains(), rig::test::rotation_ref(), sc);
  CHECK(r.summary.max_heading_error_rad < 1.0 * std::numbers::pi / 180);
  CHECK(r.col("theta").back() == doctest::Approx(std::numbers::pi / 6).epsilon(0.03));
}

TEST_CASE("chapter 7: the driver's minimum speed makes the body limit-cycle at about 0.02 rad/s") {
  const rig::sim::AirsatModel m = rig::sim::load_airsat_model("airsat");
  const double predicted = m.wheel_inertia_kgm2() * m.driver_min_speed_rad_s / m.inertia_kgm2; // eq. 7.2.3
  CHECK(predicted == doctest::Approx(0.02).epsilon(0.05));
  const auto r = run_sim(rig::test::thesis_gains(), rig::test::hold_zero(60), rig::sim::load_scenario("chapter7"));
  // before the push at 20 s the body oscillates at about the predicted speed, and keeps doing so
  const double before = peak_abs(r, "omega", 8, 20);
  CHECK(before > 0.7 * predicted);
  CHECK(before < 1.5 * predicted);
  // the push leaves its momentum in the wheel, far above the minimum-speed band: no cycle after it
  // (chapter7_test.cpp holds the return)
  const auto& t = r.col("t");
  const auto& w = r.col("wheel_speed");
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 40) REQUIRE(std::abs(w[i]) > 3 * m.driver_min_speed_rad_s);
}

TEST_CASE("chapter 7 cut-off: after the push settles the body's rate falls below 0.005 rad/s") {
  const auto r = run_sim(rig::test::thesis_gains(), rig::test::hold_zero(60), rig::sim::load_scenario("chapter7-cutoff"));
  CHECK(peak_abs(r, "omega", 8, 20) < 0.005);   // the motor stays off while nothing happens
  CHECK(peak_abs(r, "omega", 20, 25) > 0.05);   // the push
  CHECK(peak_abs(r, "omega", 35, 64) < 0.005);  // settled
  CHECK(r.summary.motor_cutoff_ticks > 0);
}
