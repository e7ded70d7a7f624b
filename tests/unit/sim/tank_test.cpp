// Issue 11: the tank running dry. The bearings lift the body while their supply carries its
// weight (Table 3.1), the body then rests on its feet with Coulomb friction; the mass falls with
// the gas used and the time left is what the flow can still use.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "run_helpers.hpp"

using rig::test::run_sim;

namespace {

// the first log row at or after ts
std::size_t row_at(const rig::test::SimResult& r, double ts) {
  const auto& t = r.col("t");
  return static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), ts) - t.begin());
}

} // namespace

TEST_CASE("actuation off, the tank emptied: the body glides while the bearings lift it and stops after") {
  const rig::sim::AirsatModel m = rig::sim::load_airsat_model("airsat");
  const rig::sim::AirsatPlant plant(m, {}, {});
  const double v0 = 0.01, w0 = 0.02;
  const rig::sim::Scenario sc = rig::sim::parse_scenario(
      fmt::format(R"({{"schema": "rig.scenario/1", "name": "dry", "initial": {{"vx": {}, "omega": {}}}, "board": {{"actuation": false}}}})", v0, w0),
      "dry.json");
  rig::sim::RunOptions opt;
  opt.dt_s = 2e-3;
  const auto r = run_sim(m, rig::test::thesis_gains(), rig::test::hold_zero(1200), sc, opt);
  const auto& t = r.col("t");
  const auto& vx = r.col("vx");
  const auto& omega = r.col("omega");
  const auto& used = r.col("gas_used");
  const auto& tank = r.col("tank_pressure");

  // where the bearings' capacity (Table 3.1, proportional to the gauge supply) falls to the weight
  const double full = plant.full_tank_kg();
  std::size_t lost = t.size();
  for (std::size_t i = 0; i < t.size(); ++i) {
    rig::sim::AirsatState s;
    s.gas_kg = full - used[i];
    if (!plant.lifted(s)) {
      lost = i;
      break;
    }
  }
  REQUIRE(lost < t.size());
  const double weight = plant.mass_kg(rig::sim::AirsatState{0, 0, 0, 0, 0, 0, 0, 0, full - used[lost]}) * m.gravity_m_s2;
  const double capacity = m.bearings * m.bearing_load_N * (tank[lost - 1] - m.ambient_pressure_Pa) / m.bearing_reference_gauge_Pa;
  CHECK(capacity == doctest::Approx(weight).epsilon(0.01));
  // bearings alone: about 16 minutes at 4 x 3.1 l/min ANR from 1 l at 200 bar
  CHECK(t[lost] > 900);
  CHECK(t[lost] < 1100);

  // gliding: no friction, the speed and rate as they started
  CHECK(vx[lost - 1] == doctest::Approx(v0).epsilon(1e-9));
  CHECK(omega[lost - 1] == doctest::Approx(w0).epsilon(1e-9));
  // on its feet: stopped within the time and distance Coulomb friction gives, and stays
  const double a = m.foot_friction * m.gravity_m_s2;
  const std::size_t stopped = row_at(r, t[lost] + v0 / a + 0.02);
  for (std::size_t i = stopped; i < t.size(); ++i) {
    REQUIRE(vx[i] == 0);
    REQUIRE(omega[i] == 0);
  }
  const double slid = r.col("x").back() - r.col("x")[lost];
  CHECK(slid == doctest::Approx(v0 * v0 / (2 * a)).epsilon(0.1));
  // the flow stopped with the lift, and the summary says no time is left
  CHECK(used.back() == doctest::Approx(used[lost]).epsilon(1e-9));
  CHECK(r.summary.time_left_s == 0);
  CHECK(r.summary.gas_left_kg == doctest::Approx(full - used.back()));
  CHECK(r.summary.gas_left_kg > 0); // the gas below the lift pressure stays in the tank
}

TEST_CASE("the mass falls with the gas used: a constant force accelerates the emptying body more") {
  rig::sim::AirsatModel m = rig::sim::load_airsat_model("airsat");
  // a free body pulled for 800 s leaves the tracking envelope (it is about mass, not tracking)
  m.envelope_position_error_m = 1e6;
  m.envelope_speed_m_s = 10;
  const rig::sim::AirsatPlant plant(m, {}, {});
  const double f = 0.01, t_end = 800;
  const rig::sim::Scenario sc = rig::sim::parse_scenario(
      fmt::format(R"({{"schema": "rig.scenario/1", "name": "pull", "board": {{"actuation": false}},
        "events": [{{"type": "force", "t": 0, "f_world_N": [{}, 0]}}]}})", f), "pull.json");
  rig::sim::RunOptions opt;
  opt.dt_s = 2e-3;
  const auto r = run_sim(m, rig::test::thesis_gains(), rig::test::hold_zero(t_end), sc, opt);
  const auto& t = r.col("t");
  const auto& used = r.col("gas_used");
  // v(t) = integral of F / m(t), m(t) = the model's mass less the gas used (trapezoids on the log)
  double v = 0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double m0 = m.mass_kg - used[i - 1], m1 = m.mass_kg - used[i];
    v += 0.5 * (f / m0 + f / m1) * (t[i] - t[i - 1]);
  }
  CHECK(r.col("vx").back() == doctest::Approx(v).epsilon(1e-5));
  // and that is measurably more than a constant mass gives
  CHECK(r.col("vx").back() > 1.005 * f * t.back() / m.mass_kg);
  // the time left is the gas the bearings can still use at the run's mean flow
  rig::sim::AirsatState s;
  s.gas_kg = plant.full_tank_kg() - r.summary.gas_used_kg;
  CHECK(r.summary.time_left_s == doctest::Approx(plant.usable_gas_kg(s) / (r.summary.gas_used_kg / r.summary.duration_s)));
  CHECK(r.summary.time_left_s > 100);
}
