// Smoothing the velocity columns of sampled trajectories (gen-trajectory --filter-hz).
#include "rig/traj/butterworth.hpp"
#include "rig/traj/sampler.hpp"

namespace rig::traj {

// --filter-hz: the velocity columns through the zero-phase low-pass at the real sample rate
// 1/dt (the thesis's Appendix A designs it for 100 Hz while sampling at 10 Hz; see
// doc/design.md, the publications' slips), then the accelerations as their derivatives
void filter_velocities(std::vector<Sample>& samples, double cutoff_hz, double period_s) {
  const Filter f = butter_lowpass(2, cutoff_hz, 1.0 / period_s);
  const auto column = [&](double Sample::*field) {
    std::vector<double> c(samples.size());
    for (std::size_t k = 0; k < samples.size(); ++k) c[k] = samples[k].*field;
    return c;
  };
  const auto put = [&](double Sample::*field, const std::vector<double>& c) {
    for (std::size_t k = 0; k < samples.size(); ++k) samples[k].*field = c[k];
  };
  const std::vector<double> vx = filtfilt(f, column(&Sample::vx));
  const std::vector<double> vy = filtfilt(f, column(&Sample::vy));
  const std::vector<double> w = filtfilt(f, column(&Sample::omega));
  put(&Sample::vx, vx);
  put(&Sample::vy, vy);
  put(&Sample::omega, w);
  put(&Sample::ax, gradient(vx, period_s));
  put(&Sample::ay, gradient(vy, period_s));
  put(&Sample::alpha, gradient(w, period_s));
}

} // namespace rig::traj
