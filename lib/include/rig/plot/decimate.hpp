#pragma once
// Decimation of long series for drawing: per pixel column, keep what a line drawn through
// every point would show (the first, lowest, highest and last point), so no spike is lost.
#include <cstddef>
#include <span>
#include <vector>

namespace rig::plot {

//! A point in device pixels.
struct PixelPoint {
  double x = 0, y = 0;
};

//! Maps data to pixels: px = x0 + (x - lo) * sx, likewise for y.
struct PixelMap {
  double x_lo = 0, x0 = 0, sx = 1;
  double y_lo = 0, y0 = 0, sy = 1;
  [[nodiscard]] PixelPoint operator()(double x, double y) const { return {x0 + (x - x_lo) * sx, y0 + (y - y_lo) * sy}; }
};

//! The points of the polyline through (x[i], y[i]) in pixels, reduced so that every run of
//! consecutive points in one pixel column keeps only its first, minimum, maximum and last
//! point (in their order). The drawn line covers the same pixels; a monotonic series of any
//! length comes down to at most four points per pixel column.
std::vector<PixelPoint> decimate(std::span<const double> x, std::span<const double> y, const PixelMap& map);

} // namespace rig::plot
