// Nice ticks (axis.hpp): 1-2-5 steps, labels with as many decimals as the step needs.
#include "rig/plot/axis.hpp"

#include <cmath>

#include <fmt/format.h>

namespace rig::plot {

double nice_step(double raw) {
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    // a little slack so that a raw step of exactly 0.2 is not pushed to 0.5 by rounding
    if (m * power >= raw * (1 - 1e-9)) return m * power;
  }
  return 10 * power;
}

Ticks nice_ticks(Range range, double target) {
  Ticks t;
  if (!(range.span() > 0)) return t;
  t.step = nice_step(range.span() / std::max(1.0, target));
  const double first = std::ceil(range.lo / t.step - 1e-9);
  const double last = std::floor(range.hi / t.step + 1e-9);
  for (double k = first; k <= last; k += 1) {
    double v = k * t.step;
    if (std::fabs(v) < t.step * 1e-9) v = 0; // an exact zero, not 1e-17
    t.values.push_back(v);
  }
  return t;
}

std::string tick_label(double value, double step) {
  const double magnitude = std::max(std::fabs(value), step);
  if (value != 0 && (magnitude >= 1e6 || step < 1e-4)) {
    // exponent notation: as many mantissa digits as the step needs at this exponent
    const int exp = static_cast<int>(std::floor(std::log10(std::fabs(value))));
    const int digits = std::max(0, exp - static_cast<int>(std::floor(std::log10(step) + 1e-9)));
    return fmt::format("{:.{}e}", value, std::min(digits, 12));
  }
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  std::string s = fmt::format("{:.{}f}", value, decimals);
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1); // never "-0.0"
  return s;
}

Range padded(Range data, double pad) {
  if (!(data.span() > 0)) {
    const double half = data.lo == 0 ? 1.0 : std::fabs(data.lo) * 0.1;
    return {data.lo - half, data.hi + half};
  }
  const double p = data.span() * pad;
  return {data.lo - p, data.hi + p};
}

} // namespace rig::plot
