// Nice ticks (axis.hpp): 1-2-5 steps at k * step, and labels in one format per axis.
#include "rig/plot/axis.hpp"

#include "rig/io/error.hpp"
#include "rig/io/flag_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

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
  for (int round = 0; round < 8; ++round) {
    // each tick k * step, never a sum of steps, so 1e6 + 0.05 is not 1000000.0500000001
    const double first = std::ceil(range.lo / t.step - 1e-9);
    const double last = std::floor(range.hi / t.step + 1e-9);
    if (!(std::fabs(first) < 1e15 && std::fabs(last) < 1e15)) break; // steps past a double's digits
    t.values.clear();
    for (double k = first; k <= last; k += 1) {
      double v = k * t.step;
      if (std::fabs(v) < t.step * 1e-9) v = 0; // an exact zero, not 1e-17
      t.values.push_back(v);
    }
    // at least two ticks, so the axis has a scale: the next smaller step when there are fewer
    if (t.values.size() >= 2) return t;
    t.step = nice_step(t.step * 0.4); // 2 to 1, 5 to 2, 1 to 0.5
  }
  // no nice steps fit (a span at the last digits of its numbers): the ends themselves
  t.step = range.span();
  t.values = {range.lo, range.hi};
  return t;
}

namespace {

// ticks in one notation with `digits` decimals (of the mantissa, in exponent notation)
std::vector<std::string> format_all(const std::vector<double>& values, bool exponent, int digits) {
  std::vector<std::string> out;
  for (double v : values) {
    const std::string s = exponent ? fmt::format("{:.{}e}", v, digits) : fmt::format("{:.{}f}", v, digits);
    // zero, or a value that rounds to it, is "0"
    out.push_back(v == 0 || s.find_first_not_of("-0.") == std::string::npos ? std::string(1, '0') : s);
  }
  return out;
}

// the labels with the fewest decimals that read back to their ticks (within a thousandth of
// the step) and tell every tick apart
std::vector<std::string> fewest(const Ticks& ticks, bool exponent) {
  for (int d = 0;; ++d) {
    auto labels = format_all(ticks.values, exponent, d);
    bool ok = true;
    for (std::size_t i = 0; i < labels.size() && ok; ++i)
      ok = std::fabs(std::strtod(labels[i].c_str(), nullptr) - ticks.values[i]) <= ticks.step * 1e-3 &&
           (i == 0 || labels[i] != labels[i - 1]);
    if (ok || d >= 17) return labels;
  }
}

std::size_t widest(const std::vector<std::string>& labels) {
  std::size_t w = 0;
  for (const auto& l : labels) w = std::max(w, l.size());
  return w;
}

} // namespace

std::vector<std::string> tick_labels(const Ticks& ticks) {
  if (ticks.values.empty()) return {};
  auto fixed = fewest(ticks, false);
  auto exponent = fewest(ticks, true);
  // exponents for an axis of large (1e6 and up) or small (below 1e-4) numbers, unless they come
  // out wider: "200000" and "1000000.05" stay fixed, "0.000015" is "1.5e-05"
  double largest = 0;
  for (double v : ticks.values) largest = std::max(largest, std::fabs(v));
  const bool extreme = largest >= 1e6 || largest < 1e-4;
  return extreme && widest(exponent) <= widest(fixed) ? exponent : fixed;
}

Range padded(Range data, double pad) {
  // an axis whose padded span overflows a double cannot be drawn (its ticks would be inf)
  if (!std::isfinite((data.hi / 4 - data.lo / 4) * 4 * (1 + 2 * pad)))
    fail_data(fmt::format("values from {} to {} span more than one axis can hold: expected a span below 1e308",
                          io::number_for_message(data.lo), io::number_for_message(data.hi)));
  if (!(data.span() > 0)) {
    const double half = data.lo == 0 ? 1.0 : std::fabs(data.lo) * 0.1;
    return {data.lo - half, data.hi + half};
  }
  const double p = data.span() * pad;
  return {data.lo - p, data.hi + p};
}

} // namespace rig::plot
