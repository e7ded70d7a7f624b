// The Mahony filter without magnetometer (thesis 5.1.2).
#include <doctest/doctest.h>

#include <cmath>

#include "rigfw/mahony.hpp"

TEST_CASE("on a level table the heading is the integrated gyro") {
  rigfw::MahonyConfig<double> c{2.0, 0.1};
  rigfw::MahonyState<double> s;
  const double gyro[3] = {0, 0, 0.3};
  const double acc[3] = {0, 0, 9.81};
  double yaw = 0;
  for (int k = 0; k < 500; ++k) {
    rigfw::mahony_update(c, s, gyro, acc, 0.01);
    yaw = rigfw::unwrap_near(rigfw::mahony_yaw(s), yaw);
  }
  CHECK(yaw == doctest::Approx(1.5).epsilon(1e-6));
  // past pi the heading stays continuous
  for (int k = 0; k < 1500; ++k) {
    rigfw::mahony_update(c, s, gyro, acc, 0.01);
    yaw = rigfw::unwrap_near(rigfw::mahony_yaw(s), yaw);
  }
  CHECK(yaw == doctest::Approx(6.0).epsilon(1e-6));
}

TEST_CASE("a tilt is pulled back toward the accelerometer's gravity") {
  rigfw::MahonyConfig<double> c{2.0, 0.0};
  rigfw::MahonyState<double> s;
  // start rolled by 0.2 rad about x
  s.q[0] = std::cos(0.1);
  s.q[1] = std::sin(0.1);
  const double gyro[3] = {0, 0, 0};
  const double acc[3] = {0, 0, 9.81};
  for (int k = 0; k < 500; ++k) rigfw::mahony_update(c, s, gyro, acc, 0.01);
  CHECK(std::abs(s.q[1]) < 1e-3);
}
