#pragma once
// Axis ranges, "nice" ticks (steps of 1, 2 or 5 times a power of ten) and their labels.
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

//! Ticks for a range with about `target` intervals, and at least two ticks: the k-th is k * step.
Ticks nice_ticks(Range range, double target);

//! The labels of an axis's ticks, all in one format: fixed decimals, or exponent notation when
//! that is clearly shorter; the fewest digits that show the step and tell the ticks apart. Zero
//! is "0", never "-0" or "0.000".
std::vector<std::string> tick_labels(const Ticks& ticks);

//! A range that can be drawn: a point or an empty range becomes a unit-wide one around it, and
//! `pad` times the span is added on either side.
Range padded(Range data, double pad);

} // namespace rig::plot
