// Butterworth low-pass design, by the steps of Octave signal's butter (1.4.3):
//   prewarp       wc = tan(pi*W/2),  W = fc/(fs/2)
//   prototype     p_k = exp(i*pi*(2k + n - 1)/(2n)), k = 1..n (p = -1 exactly for odd n, middle k)
//   scale         p_k *= wc, gain = wc^n
//   bilinear T=2  z_k = (1 + p_k)/(1 - p_k), zeros at -1, gain /= prod(1 - p_k)
//   polynomials   b = gain * poly(zeros), a = poly(poles)
#include <cmath>
#include <complex>

#include <fmt/format.h>

#include "rig/io/error.hpp"
#include "rig/traj/butterworth.hpp"

namespace rig::traj {

namespace {

using Complex = std::complex<double>;

// coefficients of prod (x - r_j), highest power first (Octave's poly)
std::vector<Complex> poly(const std::vector<Complex>& roots) {
  std::vector<Complex> y(roots.size() + 1, 0.0);
  y[0] = 1.0;
  for (std::size_t j = 0; j < roots.size(); ++j)
    for (std::size_t i = j + 1; i >= 1; --i) y[i] -= roots[j] * y[i - 1];
  return y;
}

} // namespace

Filter butter_lowpass(int order, double cutoff_hz, double sample_rate_hz) {
  if (order < 1) fail_usage(fmt::format("filter order {} is not a positive integer", order));
  const double nyquist = sample_rate_hz / 2;
  if (!(cutoff_hz > 0 && cutoff_hz < nyquist))
    fail_usage(fmt::format("--filter-hz {} is not below the Nyquist frequency {} Hz of the sample rate {} Hz (1/--dt); "
                           "expected 0 < F < {}",
                           cutoff_hz, nyquist, sample_rate_hz, nyquist));
  const double wc = std::tan(M_PI * (cutoff_hz / nyquist) / 2);
  const auto n = static_cast<std::size_t>(order);
  std::vector<Complex> poles(n);
  for (std::size_t k = 1; k <= n; ++k)
    poles[k - 1] = std::exp(Complex(0, M_PI * static_cast<double>(2 * k + n - 1) / static_cast<double>(2 * n)));
  if (n % 2 == 1) poles[(n + 1) / 2 - 1] = -1.0;
  double gain = std::pow(wc, static_cast<double>(n));
  for (auto& p : poles) p *= wc;
  Complex denom = 1.0;
  for (const auto& p : poles) denom *= (2.0 - p * 2.0) / 2.0;
  gain = (Complex(gain) / denom).real();
  std::vector<Complex> zpoles(n), zzeros(n, -1.0);
  for (std::size_t k = 0; k < n; ++k) zpoles[k] = (2.0 + poles[k] * 2.0) / (2.0 - poles[k] * 2.0);
  const auto num = poly(zzeros), den = poly(zpoles);
  Filter f;
  for (const auto& c : num) f.b.push_back((gain * c).real());
  for (const auto& c : den) f.a.push_back(c.real());
  return f;
}

// direct form II transposed, in Octave filter's order of operations
std::vector<double> filter(const Filter& f, std::span<const double> x, std::span<const double> zi) {
  const std::size_t n = std::max(f.a.size(), f.b.size());
  std::vector<double> b(n, 0.0), a(n, 0.0), z(n - 1, 0.0), y(x.size());
  for (std::size_t i = 0; i < f.b.size(); ++i) b[i] = f.b[i] / f.a[0];
  for (std::size_t i = 0; i < f.a.size(); ++i) a[i] = f.a[i] / f.a[0];
  for (std::size_t i = 0; i < z.size() && i < zi.size(); ++i) z[i] = zi[i];
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double yk = (n > 1 ? z[0] : 0.0) + b[0] * x[k];
    if (n > 1) {
      for (std::size_t j = 0; j + 2 < n; ++j) z[j] = z[j + 1] - a[j + 1] * yk + b[j + 1] * x[k];
      z[n - 2] = b[n - 1] * x[k] - a[n - 1] * yk;
    }
    y[k] = yk;
  }
  return y;
}

} // namespace rig::traj
