// Units from the column names of doc/design.md.
#include <doctest/doctest.h>

#include "rig/plot/units.hpp"

using rig::plot::axis_label;
using rig::plot::unit_of;

TEST_CASE("the standard columns have their SI units") {
  CHECK(unit_of("t") == "s");
  CHECK(unit_of("x") == "m");
  CHECK(unit_of("y") == "m");
  CHECK(unit_of("s") == "m"); // arc length
  CHECK(unit_of("theta") == "rad");
  CHECK(unit_of("vx") == "m/s");
  CHECK(unit_of("vy") == "m/s");
  CHECK(unit_of("omega") == "rad/s");
  CHECK(unit_of("ax") == "m/s²");
  CHECK(unit_of("alpha") == "rad/s²");
  CHECK(unit_of("v") == "m/s");
  CHECK(unit_of("vn") == "m/s");
  CHECK(unit_of("leg2_steer") == "rad");
  CHECK(unit_of("leg0_wheel") == "m/s");
  CHECK(unit_of("leg3_theta1") == "rad");
}

TEST_CASE("references and errors keep the unit of their quantity") {
  CHECK(unit_of("x_ref") == "m");
  CHECK(unit_of("theta_ref") == "rad");
  CHECK(unit_of("vx_ref") == "m/s");
  CHECK(unit_of("y_err") == "m");
  CHECK(unit_of("e_x") == "m");
  CHECK(unit_of("e_theta") == "rad");
}

TEST_CASE("units stated in the name, and quantity words") {
  CHECK(unit_of("angle_deg") == "deg");
  CHECK(unit_of("heading_deg") == "deg");
  CHECK(unit_of("period_s") == "s");
  CHECK(unit_of("max_torque_Nm") == "N·m");
  CHECK(unit_of("Fx") == "N");
  CHECK(unit_of("F") == "N");
  CHECK(unit_of("thrust_force") == "N");
  CHECK(unit_of("tau") == "N·m");
  CHECK(unit_of("wheel_torque") == "N·m");
  CHECK(unit_of("voltage") == "V");
  CHECK(unit_of("battery_voltage") == "V");
  CHECK(unit_of("current") == "A");
  CHECK(unit_of("bus_V") == "V");
}

TEST_CASE("names that do not say have no unit") {
  CHECK(unit_of("state") == "");
  CHECK(unit_of("foo") == "");
  CHECK(unit_of("Flag") == ""); // a word that starts with F is not a force
  CHECK(unit_of("_m") == "");
}

TEST_CASE("axis labels group names by unit") {
  CHECK(axis_label({"x", "y"}) == "x, y [m]");
  CHECK(axis_label({"x", "theta", "y"}) == "x, y [m]; theta [rad]");
  CHECK(axis_label({"state"}) == "state");
  CHECK(axis_label({"x", "x"}) == "x [m]");
}
