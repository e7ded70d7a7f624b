// Sensing modes, faults and the gas supply, through whole runs and the plant.
#include <doctest/doctest.h>

#include <cmath>

#include "rig/sim/airsat_plant.hpp"
#include "run_helpers.hpp"

using rig::test::run_sim;

namespace {

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

} // namespace

TEST_CASE("IMU dead reckoning drifts (thesis 5.1.2), ideal sensing holds the origin") {
  const std::string ref = rig::test::hold_zero(30);
  const auto ideal = run_sim(rig::test::thesis_gains(), ref, rig::sim::Scenario{});
  const auto imu = run_sim(rig::test::thesis_gains(), ref, rig::sim::load_scenario("imu-sensing"));
  CHECK(ideal.summary.max_position_error_m < 0.005);
  // an accelerometer bias of 2 mm/s^2 integrated twice: the board steers the true body away
  CHECK(imu.summary.max_position_error_m > 0.1);
  // while what it believes stays near the reference
  CHECK(max_abs(imu.col("x_est")) < 0.02);
}

TEST_CASE("tracker sensing: noisy and late, but it holds the body near the origin") {
  rig::sim::Scenario sc;
  sc.position = rig::sim::PositionSensing::tracker;
  sc.attitude = rig::sim::AttitudeSensing::tracker;
  const auto r = run_sim(rig::test::thesis_gains(), rig::test::hold_zero(20), sc);
  CHECK(r.summary.max_position_error_m > 0);
  CHECK(r.summary.max_position_error_m < 0.05);
  // the same seed gives the same run, another seed another
  const auto again = run_sim(rig::test::thesis_gains(), rig::test::hold_zero(20), sc);
  CHECK(again.summary.max_position_error_m == r.summary.max_position_error_m);
  rig::sim::RunOptions o;
  o.seed = 7;
  const auto other = run_sim(rig::test::thesis_gains(), rig::test::hold_zero(20), sc, o);
  CHECK(other.summary.max_position_error_m != r.summary.max_position_error_m);
}

TEST_CASE("a valve stuck open pushes the body away; one stuck closed leaves its direction unserved") {
  const auto open = run_sim(rig::test::thesis_gains(), rig::test::hold_zero(20),
                            rig::sim::parse_scenario(R"({"schema":"rig.scenario/1","events":[{"type":"valve_fault","t":5,"valve":"+x","mode":"stuck_open"}]})", "s.json"));
  CHECK(open.summary.max_position_error_m > 0.05);
  CHECK(open.col("x").back() > 0.05);
  // the -x valve is stuck closed and a steady +x-ward push... the board cannot pull back
  const auto stuck_closed = rig::sim::parse_scenario(R"({"schema":"rig.scenario/1","events":[
                                {"type":"valve_fault","t":0,"valve":"-x","mode":"stuck_closed"},
                                {"type":"force","t":5,"f_world_N":[0.2,0]}]})", "s.json");
  const auto closed = run_sim(rig::test::thesis_gains(), rig::test::hold_zero(12), stuck_closed);
  CHECK(closed.col("x").back() > 0.5);
  // held longer, the push carries the body beyond the envelope's position error: diverged
  CHECK_THROWS_WITH_AS(run_sim(rig::test::thesis_gains(), rig::test::hold_zero(20), stuck_closed),
                       doctest::Contains("position error"), rig::Error);
}

TEST_CASE("a push is rejected by the integral action") {
  const auto r = run_sim(rig::test::thesis_gains(), rig::test::hold_zero(40),
                         rig::sim::parse_scenario(R"({"schema":"rig.scenario/1","events":[{"type":"force","t":10,"f_world_N":[0,0.3]}]})", "s.json"));
  CHECK(r.summary.max_position_error_m > 0.001);
  CHECK(std::abs(r.col("e_y").back()) < 0.002);
}

TEST_CASE("gas: the bearings alone set the time left; thrust falls once the tank is under the regulator") {
  const auto r = run_sim(rig::test::thesis_gains(), rig::test::hold_zero(10), rig::sim::Scenario{});
  const rig::sim::AirsatModel m = rig::sim::load_airsat_model("airsat");
  CHECK(r.summary.gas_used_kg > m.bearing_flow_kg_s * r.summary.duration_s * 0.999);
  CHECK(r.summary.time_left_s > 600);
  CHECK(r.summary.time_left_s < 1200);

  const rig::sim::AirsatPlant plant(m, {}, {});
  rig::sim::AirsatState s;
  rig::sim::AirsatInput u;
  u.valve_open[0] = true;
  rig::sim::AirsatState ds;
  rig::sim::AirsatOutputs o;
  s.gas_kg = plant.full_tank_kg();
  plant.derivative(s, u, ds, &o);
  CHECK(o.supply_Pa == m.thruster_regulator_Pa);
  CHECK(ds.vx * m.mass_kg == doctest::Approx(m.nozzles_per_valve * plant.nominal_nozzle_thrust_N()));
  const double full = ds.vx;
  // 4 bar in the tank: the regulator passes what there is
  s.gas_kg = plant.full_tank_kg() * 4e5 / m.tank_pressure_Pa;
  plant.derivative(s, u, ds, &o);
  CHECK(o.supply_Pa == doctest::Approx(4e5));
  CHECK(ds.vx > 0);
  CHECK(ds.vx < 0.6 * full);
  CHECK(ds.gas_kg < 0);
}

TEST_CASE("a tilted table accelerates the free body down its slope") {
  const rig::sim::AirsatModel m = rig::sim::load_airsat_model("airsat");
  rig::sim::Surface tilt;
  tilt.slope = {0.001, -0.002};
  const rig::sim::AirsatPlant plant(m, tilt, {});
  rig::sim::AirsatState s, ds;
  s.gas_kg = plant.full_tank_kg(); // on its bearings
  plant.derivative(s, rig::sim::AirsatInput{}, ds);
  CHECK(ds.vx == doctest::Approx(-m.gravity_m_s2 * 0.001));
  CHECK(ds.vy == doctest::Approx(m.gravity_m_s2 * 0.002));
}
