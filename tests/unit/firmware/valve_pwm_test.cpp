// Valve duties from the body-frame force by sign (thesis 5.1.3).
#include <doctest/doctest.h>

#include "airsat/valve_pwm.hpp"

TEST_CASE("each component opens the valve on its side, over twice one nozzle's thrust") {
  const rigfw::ValveConfig<double> c{0.5, 2};
  double d[4];
  rigfw::valve_duties(c, {0.25, -0.5}, d);
  CHECK(d[rigfw::valve_plus_x] == doctest::Approx(0.25));
  CHECK(d[rigfw::valve_minus_x] == 0.0);
  CHECK(d[rigfw::valve_plus_y] == 0.0);
  CHECK(d[rigfw::valve_minus_y] == doctest::Approx(0.5));
  rigfw::valve_duties(c, {-3.0, 0.0}, d);
  CHECK(d[rigfw::valve_minus_x] == 1.0); // saturated
  CHECK(d[rigfw::valve_plus_x] == 0.0);
  CHECK(d[rigfw::valve_plus_y] == 0.0);
  CHECK(d[rigfw::valve_minus_y] == 0.0);
}

TEST_CASE("world to body and back") {
  const double c = 0.6, s = 0.8; // theta = atan2(0.8, 0.6)
  const auto b = rigfw::world_to_body(rigfw::Vec2<double>{1.0, 0.0}, c, s);
  CHECK(b.x == doctest::Approx(0.6));
  CHECK(b.y == doctest::Approx(-0.8)); // the world x axis seen from a body turned counterclockwise
  const auto w = rigfw::body_to_world(b, c, s);
  CHECK(w.x == doctest::Approx(1.0));
  CHECK(w.y == doctest::Approx(0.0));
}
