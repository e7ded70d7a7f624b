#pragma once
// Sensor models sampled at the board's ticks: an MPU-9250-like IMU (white noise and bias, seeded)
// and an external tracker (noise and latency).
#include <cstdint>
#include <deque>
#include <random>

#include "rig/sim/airsat_model.hpp"
#include "rig/sim/airsat_plant.hpp"

namespace rig::sim {

struct ImuReading {
  double gyro[3];
  double accel[3];
};

//! IMU: gyro = omega + bias + noise; accelerometer = the period's mean acceleration in the body
//! frame + bias + noise, with +g along z. Noise sigma = density * sqrt(rate / 2).
class ImuModel {
 public:
  ImuModel(const AirsatModel& m, double period_s, double gyro_bias, double accel_bias, std::uint64_t seed);
  ImuReading sample(const AirsatState& now, double ax_world, double ay_world);

 private:
  double gyro_sigma_, accel_sigma_, gyro_bias_, accel_bias_, g_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> n_{0.0, 1.0};
};

//! Tracker: the pose and twist of `latency` ago plus white noise.
class TrackerModel {
 public:
  TrackerModel(const AirsatModel& m, double period_s, std::uint64_t seed);
  void sample(const AirsatState& now, double (&out)[6]);

 private:
  const AirsatModel& m_;
  std::size_t delay_ticks_;
  std::deque<AirsatState> past_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> n_{0.0, 1.0};
};

} // namespace rig::sim
