// Settling and rise times of a step response (the usual control-textbook definitions, measured
// from the start of the step, the crossings interpolated between samples).
#include "rig/sim/step_response.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rig::sim {

StepResponse step_response(std::span<const double> t, std::span<const double> y, double band, double rise_fraction) {
  if (t.size() != y.size() || t.size() < 2) throw std::invalid_argument("step_response: needs two or more samples, as many t as y");
  StepResponse r;
  r.y0 = y.front();
  r.yf = y.back();
  const double span = std::abs(r.yf - r.y0);
  if (!(span > 0)) throw std::invalid_argument("step_response: the response ends where it starts");
  const double dir = r.yf > r.y0 ? 1.0 : -1.0;

  // settle: after the last sample outside the band, where it crosses the band's edge
  const double half = band * span;
  std::size_t last_out = y.size();
  for (std::size_t i = y.size(); i-- > 0;)
    if (std::abs(y[i] - r.yf) > half) {
      last_out = i;
      break;
    }
  if (last_out < y.size()) {
    const std::size_t i = last_out;
    const double edge = r.yf + (y[i] > r.yf ? half : -half);
    const double f = (y[i] - edge) / (y[i] - y[i + 1]);
    r.settle_time_s = t[i] + f * (t[i + 1] - t[i]) - t[0];
  }

  // rise: the first sample at or past the rise level, and where it crossed it
  const double level = r.y0 + rise_fraction * (r.yf - r.y0);
  for (std::size_t i = 1; i < y.size(); ++i)
    if (dir * (y[i] - level) >= 0) {
      const double f = (level - y[i - 1]) / (y[i] - y[i - 1]);
      r.rise_time_s = t[i - 1] + f * (t[i] - t[i - 1]) - t[0];
      break;
    }

  // overshoot: past yf, away from y0
  for (double v : y) r.overshoot = std::max(r.overshoot, dir * (v - r.yf) / span);
  return r;
}

} // namespace rig::sim
