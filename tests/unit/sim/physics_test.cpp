// Physics checks of the plant alone: conservation, free motion, the nozzle, the valve model.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "rig/sim/airsat_model.hpp"
#include "rig/sim/airsat_plant.hpp"
#include "rig/sim/nozzle.hpp"
#include "rig/sim/valve.hpp"

using namespace rig::sim;

TEST_CASE("no actuation: body plus wheel angular momentum conserved to 1e-9 over 100 s") {
  const AirsatModel m = load_airsat_model("airsat");
  const AirsatPlant plant(m, Surface{}, ThrusterErrors{});
  AirsatState s;
  s.omega = 0.03;
  s.wheel_rad_s = 40.0;
  s.gas_kg = plant.full_tank_kg();
  const double L0 = plant.angular_momentum(s);
  AirsatInput u; // valves shut, driver disabled
  for (int k = 0; k < 100000; ++k) plant.advance(s, u, 1e-3);
  CHECK(std::abs(plant.angular_momentum(s) - L0) <= 1e-9 * std::abs(L0));
  CHECK(s.theta == doctest::Approx(3.0).epsilon(1e-9));
}

TEST_CASE("the motor only trades momentum between wheel and body") {
  const AirsatModel m = load_airsat_model("airsat");
  const AirsatPlant plant(m, Surface{}, ThrusterErrors{});
  AirsatState s;
  s.gas_kg = plant.full_tank_kg();
  AirsatInput u;
  u.driver = {true, 60.0};
  const double L0 = plant.angular_momentum(s); // zero
  for (int k = 0; k < 100000; ++k) {
    if (k == 50000) u.driver.set_rad_s = -30.0;
    plant.advance(s, u, 1e-3);
  }
  CHECK(s.wheel_rad_s == doctest::Approx(-30.0).epsilon(1e-3)); // the speed loop got there
  CHECK(std::abs(s.omega) > 0.05);                               // and the body turned the other way
  const double scale = m.wheel_inertia_kgm2() * 30.0;
  CHECK(std::abs(plant.angular_momentum(s) - L0) <= 1e-9 * scale);
}

TEST_CASE("the free body moves in a straight line at constant speed, whatever it spins") {
  const AirsatModel m = load_airsat_model("airsat");
  const AirsatPlant plant(m, Surface{}, ThrusterErrors{});
  AirsatState s;
  s.vx = 0.05;
  s.vy = -0.02;
  s.omega = 0.4;
  s.wheel_rad_s = -100;
  s.gas_kg = plant.full_tank_kg(); // the bearings lift it; their flow exerts no force
  AirsatInput u;
  for (int k = 1; k <= 100000; ++k) {
    plant.advance(s, u, 1e-3);
    if (k % 10000 == 0) {
      const double t = k * 1e-3;
      // along the line to round-off of 1e5 steps, and no drift across it
      CHECK(std::abs(s.x - 0.05 * t) < 1e-10);
      CHECK(std::abs(s.y + 0.02 * t) < 1e-10);
      CHECK(std::abs(s.x * -0.02 - s.y * 0.05) / std::hypot(0.05, 0.02) < 1e-10);
    }
  }
  CHECK(s.vx == 0.05);
  CHECK(s.vy == -0.02);
}

TEST_CASE("choked nozzle at 7 bar: Figure 4.6's mass flow, thrust = mdot Ve + (pe - p0) A") {
  const NozzleGas g{std::numbers::pi / 4 * 1e-6, 293, 1.4, 287, 101325};
  const NozzleFlow f = nozzle_flow(g, 7e5);
  CHECK(f.choked);
  // Figure 4.6 with the NASA exponent -(g+1)/(2(g-1)): mdot = A p / sqrt(T) sqrt(g/R) ((g+1)/2)^-3
  const double mdot = g.throat_area_m2 * 7e5 / std::sqrt(293.0) * std::sqrt(1.4 / 287) * std::pow(1.2, -3.0);
  CHECK(f.mass_flow_kg_s == doctest::Approx(mdot).epsilon(1e-12));
  const double te = 293 / 1.2, ve = std::sqrt(1.4 * 287 * te), pe = 7e5 * std::pow(1.2, -3.5);
  CHECK(f.thrust_N == doctest::Approx(mdot * ve + (pe - 101325) * g.throat_area_m2).epsilon(1e-12));
  CHECK(f.thrust_N == doctest::Approx(0.6175).epsilon(1e-3));
  // below the critical ratio the flow is subsonic, and there is none at ambient
  CHECK_FALSE(nozzle_flow(g, 1.5e5).choked);
  CHECK(nozzle_flow(g, 1.5e5).thrust_N > 0);
  CHECK(nozzle_flow(g, 101325).thrust_N == 0);
}

TEST_CASE("valve: no opening below 0.1, fully open above 0.9, low-pass in between") {
  const ValveParams p{0.01, 0.1, 0.9, 0.0}; // no filter: the command passes
  ValveState v;
  valve_period_start(p, v, 0.05, 0.0);
  CHECK(v.duty == 0);
  CHECK_FALSE(valve_open_at(p, v, 0.0));
  valve_period_start(p, v, 0.95, 0.01);
  CHECK(v.duty == 1);
  CHECK(valve_open_at(p, v, 0.0199));
  valve_period_start(p, v, 0.4, 0.02);
  CHECK(valve_close_time(p, v) == doctest::Approx(0.024));
  CHECK(valve_open_at(p, v, 0.0239));
  CHECK_FALSE(valve_open_at(p, v, 0.0241));
  const ValveParams lp{0.01, 0.1, 0.9, 0.01}; // filter constant = one period: half way each period
  ValveState w;
  valve_period_start(lp, w, 0.8, 0.0);
  CHECK(w.filtered == doctest::Approx(0.4));
  valve_period_start(lp, w, 0.8, 0.01);
  CHECK(w.filtered == doctest::Approx(0.6));
  w.fault = ValveFault::stuck_closed;
  valve_period_start(lp, w, 1.0, 0.02);
  CHECK(w.duty == 0);
}
