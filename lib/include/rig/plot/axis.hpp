#pragma once
// Axis ranges and "nice" ticks: steps of 1, 2 or 5 times a power of ten.
#include <string>
#include <vector>

namespace rig::plot {

//! A closed range of data values.
struct Range {
  double lo = 0, hi = 0;
  [[nodiscard]] double span() const { return hi - lo; }
};

//! The smallest step of 1, 2 or 5 times a power of ten that is at least `raw` (> 0).
double nice_step(double raw);

//! Ticks of an axis: every multiple of `step` inside the range.
struct Ticks {
  double step = 1;
  std::vector<double> values;
};

//! Ticks for a range with about `target` intervals (at least 1).
Ticks nice_ticks(Range range, double target);

//! The label of a tick: fixed decimals enough for the step, or exponent notation for very large
//! or very small numbers; never "-0".
std::string tick_label(double value, double step);

//! A range that can be drawn: a point or an empty range becomes a unit-wide one around it, and
//! `pad` times the span is added on either side.
Range padded(Range data, double pad);

} // namespace rig::plot
