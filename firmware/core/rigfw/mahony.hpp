#pragma once
// Attitude by a Mahony complementary filter without magnetometer (thesis 5.1.2): the gyro is
// integrated as a quaternion and its tilt corrected toward the accelerometer's gravity; yaw has no
// absolute reference, so on a level table it is the integrated gyro (and drifts with its bias).
#include <cmath>

namespace rigfw {

template <class S>
struct MahonyConfig {
  S kp = S(1.0); //!< proportional gain on the gravity error (1/s)
  S ki = S(0.0); //!< integral gain on the gravity error (1/s^2)
};

template <class S>
struct MahonyState {
  S q[4] = {S(1), S(0), S(0), S(0)}; //!< body-to-world quaternion (w, x, y, z)
  S integral[3] = {};                //!< integral feedback (rad/s)
};

//! One sample: gyro (rad/s) and accelerometer (m/s^2, any scale) in the body frame.
template <class S>
void mahony_update(const MahonyConfig<S>& c, MahonyState<S>& s, const S (&gyro)[3], const S (&accel)[3], S dt_s) {
  using std::sqrt;
  S gx = gyro[0], gy = gyro[1], gz = gyro[2];
  S* q = s.q;
  const S an = sqrt(accel[0] * accel[0] + accel[1] * accel[1] + accel[2] * accel[2]);
  if (an > S(0)) {
    const S ax = accel[0] / an, ay = accel[1] / an, az = accel[2] / an;
    // gravity's direction in the body frame as the quaternion predicts it
    const S vx = S(2) * (q[1] * q[3] - q[0] * q[2]);
    const S vy = S(2) * (q[0] * q[1] + q[2] * q[3]);
    const S vz = q[0] * q[0] - q[1] * q[1] - q[2] * q[2] + q[3] * q[3];
    // error = measured x predicted
    const S ex = ay * vz - az * vy, ey = az * vx - ax * vz, ez = ax * vy - ay * vx;
    if (c.ki > S(0)) {
      s.integral[0] += c.ki * ex * dt_s;
      s.integral[1] += c.ki * ey * dt_s;
      s.integral[2] += c.ki * ez * dt_s;
    }
    gx += c.kp * ex + s.integral[0];
    gy += c.kp * ey + s.integral[1];
    gz += c.kp * ez + s.integral[2];
  }
  // q += 0.5 q (x) (0, g) dt, then renormalize
  const S h = S(0.5) * dt_s;
  const S q0 = q[0], q1 = q[1], q2 = q[2], q3 = q[3];
  q[0] += h * (-q1 * gx - q2 * gy - q3 * gz);
  q[1] += h * (q0 * gx + q2 * gz - q3 * gy);
  q[2] += h * (q0 * gy - q1 * gz + q3 * gx);
  q[3] += h * (q0 * gz + q1 * gy - q2 * gx);
  const S n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int i = 0; i < 4; ++i) q[i] /= n;
}

//! Heading (yaw about the table's normal) of the filter's quaternion, in (-pi, pi].
template <class S>
S mahony_yaw(const MahonyState<S>& s) {
  using std::atan2;
  const S* q = s.q;
  return atan2(S(2) * (q[0] * q[3] + q[1] * q[2]), S(1) - S(2) * (q[2] * q[2] + q[3] * q[3]));
}

//! Continuous heading: `yaw` unwrapped next to the previous heading `prev` (no jump at +-pi).
template <class S>
S unwrap_near(S yaw, S prev) {
  const S two_pi = S(6.283185307179586);
  S d = yaw - prev;
  while (d > S(3.141592653589793)) d -= two_pi;
  while (d < -S(3.141592653589793)) d += two_pi;
  return prev + d;
}

} // namespace rigfw
