#include "rig/sim/sensors.hpp"

#include <cmath>

namespace rig::sim {

ImuModel::ImuModel(const AirsatModel& m, double period_s, double gyro_bias, double accel_bias, std::uint64_t seed)
    : gyro_sigma_(m.gyro_noise_density * std::sqrt(0.5 / period_s)),
      accel_sigma_(m.accel_noise_density * std::sqrt(0.5 / period_s)),
      gyro_bias_(m.gyro_bias_rad_s + gyro_bias),
      accel_bias_(m.accel_bias_m_s2 + accel_bias),
      g_(m.gravity_m_s2),
      rng_(seed) {}

ImuReading ImuModel::sample(const AirsatState& s, double ax_w, double ay_w) {
  ImuReading r{};
  r.gyro[0] = gyro_sigma_ * n_(rng_);
  r.gyro[1] = gyro_sigma_ * n_(rng_);
  r.gyro[2] = s.omega + gyro_bias_ + gyro_sigma_ * n_(rng_);
  // world acceleration into the body frame: R(theta)^T a
  const double c = std::cos(s.theta), sn = std::sin(s.theta);
  r.accel[0] = c * ax_w + sn * ay_w + accel_bias_ + accel_sigma_ * n_(rng_);
  r.accel[1] = -sn * ax_w + c * ay_w + accel_bias_ + accel_sigma_ * n_(rng_);
  r.accel[2] = g_ + accel_sigma_ * n_(rng_);
  return r;
}

TrackerModel::TrackerModel(const AirsatModel& m, double period_s, std::uint64_t seed)
    : m_(m), delay_ticks_(static_cast<std::size_t>(std::llround(m.tracker_latency_s / period_s))), rng_(seed) {}

void TrackerModel::sample(const AirsatState& now, double (&out)[6]) {
  past_.push_back(now);
  while (past_.size() > delay_ticks_ + 1) past_.pop_front();
  const AirsatState& s = past_.front();
  out[0] = s.x + m_.tracker_position_noise_m * n_(rng_);
  out[1] = s.y + m_.tracker_position_noise_m * n_(rng_);
  out[2] = s.theta + m_.tracker_heading_noise_rad * n_(rng_);
  out[3] = s.vx + m_.tracker_velocity_noise_m_s * n_(rng_);
  out[4] = s.vy + m_.tracker_velocity_noise_m_s * n_(rng_);
  out[5] = s.omega + m_.tracker_omega_noise_rad_s * n_(rng_);
}

} // namespace rig::sim
