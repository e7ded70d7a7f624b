// Thesis 7.2.2: the push on the zero-heading hold. The cycle before the push and the return after
// it under the chosen reading of 5.1.3 (the torque integrates from the ramped speed) and of 7.2.1
// (at minimum speed the motor keeps its direction), with Appendix A's two weight sets (for
// trajectories and for holding zero) and Table 7.1's, and what the other readings do.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "run_helpers.hpp"

using rig::test::run_sim;

namespace {

constexpr double deg = std::numbers::pi / 180;
constexpr double run_s = 120; // the 120 s run

struct Window {
  double mean_abs = 0, max_abs = 0;
};

// |column| over [t0, t1) of the log
Window window(const rig::test::SimResult& r, const std::string& col, double t0, double t1) {
  const auto& t = r.col("t");
  const auto& v = r.col(col);
  Window w;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!(t[i] >= t0 && t[i] < t1)) continue;
    w.mean_abs += std::abs(v[i]);
    w.max_abs = std::max(w.max_abs, std::abs(v[i]));
    ++n;
  }
  REQUIRE(n > 0);
  w.mean_abs /= n;
  return w;
}

// the scenario's push: its start and end
struct Push {
  double t0, t1;
};
Push push_of(const rig::sim::Scenario& sc) {
  for (const auto& e : sc.events)
    if (e.kind == rig::sim::ScenarioEvent::Kind::torque) return {e.t_s, e.t_s + e.duration_s};
  FAIL("the scenario has no push");
  return {};
}

// the body's slow heading mode under the LQI law with an ideal torque actuator:
// I s^2 + K_omega s + K_theta = 0, the root nearer zero (Appendix A's weights make it slow)
double slow_heading_rate(const rigfw::LqiGains<double>& g, double inertia) {
  const double kt = g.K_state[2][2], kw = g.K_state[2][5];
  const double disc = kw * kw - 4 * inertia * kt;
  REQUIRE(disc > 0);
  return (kw - std::sqrt(disc)) / (2 * inertia);
}

// the limit cycle of 7.2.1 before the push (the thesis: about 0.02 rad/s)
void check_cycle_before(const rig::test::SimResult& r, const Push& push) {
  const Window before = window(r, "omega", 8, push.t0);
  CHECK(before.max_abs > 0.01);
  CHECK(before.max_abs < 0.035);
}

// the push moves the heading well out of the band (the wheel's ramp takes seconds to stop it),
// and from 30 s after it to the end of the run it is back: mean under 1 degree, maximum under 2
void check_back_in_band(const rig::test::SimResult& r, const Push& push) {
  CHECK(window(r, "e_theta", push.t0, push.t1 + 10).max_abs > 5 * deg);
  const Window after = window(r, "e_theta", push.t1 + 30, run_s + 3);
  CHECK(after.mean_abs < 1 * deg);
  CHECK(after.max_abs < 2 * deg);
}

} // namespace

TEST_CASE("chapter 7 push, Appendix A's trajectory weights: the cycle before, no wind-up after, the return at the design's rate") {
  const rig::sim::AirsatModel m = rig::sim::load_airsat_model("airsat");
  const rig::sim::Scenario sc = rig::sim::load_scenario("chapter7");
  const Push push = push_of(sc);
  for (const double scale : {1.0, 1e-4}) {
    CAPTURE(scale);
    const auto g = rig::test::thesis_gains(scale);
    const auto r = run_sim(m, g, rig::test::hold_zero(run_s), sc);
    check_cycle_before(r, push);
    CHECK(window(r, "e_theta", 8, push.t0).max_abs < 2 * deg);
    // after the push the body comes back without a cycle (the wind-up reading cycles at 0.028 rad/s)
    CHECK(window(r, "omega", push.t1 + 30, run_s).max_abs < 0.005);
    // and the heading error decays at the rate of the design's slow mode (69 s for these weights),
    // which is what keeps it from the band within 30 s of the push (bench/chapter7.md)
    const auto& t = r.col("t");
    const auto& e = r.col("e_theta");
    const auto at = [&](double ts) { return std::abs(e[static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), ts) - t.begin())]); };
    const double rate = std::log(at(push.t1 + 40) / at(run_s)) / (run_s - push.t1 - 40);
    CHECK(rate == doctest::Approx(slow_heading_rate(g, m.inertia_kgm2)).epsilon(0.15));
  }
}

TEST_CASE("chapter 7 push, Appendix A's zero-hold weights: the cycle before, the heading back in its band") {
  // the weights Appendix A's listing gives for holding zero (lines 260-262), as solved and with
  // the board's 1/10000 integral scale: the test the issue asks of Appendix A's weights
  const rig::sim::AirsatModel m = rig::sim::load_airsat_model("airsat");
  const rig::sim::Scenario sc = rig::sim::load_scenario("chapter7");
  const Push push = push_of(sc);
  for (const double scale : {1.0, 1e-4}) {
    CAPTURE(scale);
    const auto g = rig::test::thesis_hold_gains(scale);
    const auto r = run_sim(m, g, rig::test::hold_zero(run_s), sc);
    check_cycle_before(r, push);
    check_back_in_band(r, push);
    // the heading mode these weights give is fast (seconds), where the trajectory weights' is 69 s
    CHECK(1 / slow_heading_rate(g, m.inertia_kgm2) < 10);
  }
}

TEST_CASE("chapter 7 push, Table 7.1's weights (epsilon_theta = 1 rad): the heading returns to its band") {
  const rig::sim::Scenario sc = rig::sim::load_scenario("chapter7");
  const Push push = push_of(sc);
  const auto r = run_sim(rig::test::table71_gains(), rig::test::hold_zero(run_s), sc);
  check_cycle_before(r, push);
  check_back_in_band(r, push);
}

TEST_CASE("the other reading of 5.1.3 (a separate theoretical speed) winds up and keeps the heading off") {
  rig::sim::AirsatModel m = rig::sim::load_airsat_model("airsat");
  m.wheel_integrates_ramped = false;
  const rig::sim::Scenario sc = rig::sim::load_scenario("chapter7");
  const Push push = push_of(sc);
  const auto r = run_sim(m, rig::test::thesis_gains(), rig::test::hold_zero(run_s), sc);
  // the figures: 9.5 to 11 degrees off for the rest of the run, cycling
  CHECK(window(r, "e_theta", push.t1 + 30, run_s).mean_abs > 5 * deg);
  CHECK(window(r, "omega", push.t1 + 30, run_s).max_abs > 0.02);
  // with Table 7.1's weights the cycle after the push is about three times the one before
  const auto t = run_sim(m, rig::test::table71_gains(), rig::test::hold_zero(run_s), sc);
  CHECK(window(t, "omega", push.t1 + 30, run_s).max_abs > 0.05);
}

TEST_CASE("the other reading of 7.2.1 (minimum speed in the pin's direction): a dithering command averages the cycle away") {
  rig::sim::AirsatModel m = rig::sim::load_airsat_model("airsat");
  m.driver_min_speed_keeps_direction = false;
  const rig::sim::Scenario sc = rig::sim::load_scenario("chapter7");
  const Push push = push_of(sc);
  // Table 7.1's command crosses zero every tick or two and the wheel never leaves standstill,
  // where the thesis measured +-0.02 rad/s before the push (Figures 7.5, 7.7)
  const auto r = run_sim(m, rig::test::table71_gains(), rig::test::hold_zero(run_s), sc);
  CHECK(window(r, "omega", 8, push.t0).max_abs < 0.005);
  CHECK(window(r, "wheel_speed", 8, push.t0).max_abs < 0.5 * m.driver_min_speed_rad_s);
}
