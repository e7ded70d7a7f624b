// Zero-phase filtering, by the steps of Octave signal's filtfilt (1.4.3):
//   pad      v = [2*x(1) - x(m+1:-1:2); x; 2*x(end) - x(end-1:-1:end-m)],  m = 3*(n-1)
//   state    si = steady state of a unit step (Likhterov & Kopeika 2003):
//            si_j = sum_{i>j} (b_i - kdc*a_i), kdc = sum(b)/sum(a)
//   passes   forward from si*v(1), then backward from si*(last output), keep the middle.
#include <cmath>

#include <fmt/format.h>

#include "rig/io/error.hpp"
#include "rig/traj/butterworth.hpp"

namespace rig::traj {

std::vector<double> filtfilt(const Filter& f, std::span<const double> x) {
  const std::size_t n = std::max(f.a.size(), f.b.size());
  const std::size_t m = 3 * (n - 1);
  if (x.size() <= m)
    fail_data(fmt::format("filtering needs more than {} samples; the trajectory has {}", m, x.size()));
  std::vector<double> b(f.b), a(f.a);
  b.resize(n, 0.0);
  a.resize(n, 0.0);
  // steady-state initial conditions
  double sb = 0, sa = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sb += b[i];
    sa += a[i];
  }
  const double kdc = sb / sa;
  std::vector<double> si(n, 0.0);
  if (std::isfinite(kdc)) {
    double acc = 0;
    for (std::size_t i = n; i-- > 0;) {
      acc += b[i] - kdc * a[i];
      si[i] = acc;
    }
  }
  si.erase(si.begin());
  // odd reflection at both ends
  const std::size_t lx = x.size();
  std::vector<double> v;
  v.reserve(lx + 2 * m);
  for (std::size_t i = m; i >= 1; --i) v.push_back(2 * x[0] - x[i]);
  v.insert(v.end(), x.begin(), x.end());
  for (std::size_t i = 1; i <= m; ++i) v.push_back(2 * x[lx - 1] - x[lx - 1 - i]);
  // forward pass, then the reversed pass
  std::vector<double> z(si.size());
  for (std::size_t i = 0; i < si.size(); ++i) z[i] = si[i] * v.front();
  std::vector<double> fwd = filter(f, v, z);
  std::vector<double> rev(fwd.rbegin(), fwd.rend());
  for (std::size_t i = 0; i < si.size(); ++i) z[i] = si[i] * fwd.back();
  std::vector<double> back = filter(f, rev, z);
  std::vector<double> y(lx);
  for (std::size_t k = 0; k < lx; ++k) y[k] = back[back.size() - 1 - (m + k)];
  return y;
}

std::vector<double> gradient(std::span<const double> x, double dt) {
  const std::size_t n = x.size();
  std::vector<double> d(n, 0.0);
  if (n < 2) return d;
  d[0] = (x[1] - x[0]) / dt;
  d[n - 1] = (x[n - 1] - x[n - 2]) / dt;
  for (std::size_t k = 1; k + 1 < n; ++k) d[k] = (x[k + 1] - x[k - 1]) / (2 * dt);
  return d;
}

} // namespace rig::traj
