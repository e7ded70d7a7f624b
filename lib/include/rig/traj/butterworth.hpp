#pragma once
// Butterworth low-pass design and zero-phase filtering, equal to Octave's butter + filtfilt.
#include <span>
#include <vector>

namespace rig::traj {

//! Transfer function coefficients b (numerator) and a (denominator, a[0] = 1).
struct Filter {
  std::vector<double> b, a;
};

//! Digital Butterworth low-pass of `order` with cutoff `cutoff_hz` at `sample_rate_hz`:
//! prewarped analog prototype and bilinear transform, as Octave's butter(n, fc/(fs/2)).
//! A cutoff not in (0, fs/2) is a usage error naming --filter-hz.
Filter butter_lowpass(int order, double cutoff_hz, double sample_rate_hz);

//! Direct form II transposed filtering with initial state `zi` (size max(|a|,|b|)-1), like
//! Octave's filter(b, a, x, zi).
std::vector<double> filter(const Filter& f, std::span<const double> x, std::span<const double> zi);

//! Forward-backward filtering as Octave signal's filtfilt: odd reflection of 3*(n-1) samples
//! at each end, steady-state initial conditions scaled by the first sample of each pass.
//! Needs more than 3*(n-1) samples (a data error otherwise).
std::vector<double> filtfilt(const Filter& f, std::span<const double> x);

//! Derivative of samples at spacing dt: central differences inside, one-sided at the ends
//! (Octave's gradient).
std::vector<double> gradient(std::span<const double> x, double dt);

} // namespace rig::traj
