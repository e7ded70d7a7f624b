// Per-pixel-column decimation (decimate.hpp): the min/max reduction ("M4") of runs of points
// that fall in one pixel column.
#include "rig/plot/decimate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace rig::plot {

std::vector<PixelPoint> decimate(std::span<const double> x, std::span<const double> y, const PixelMap& map) {
  std::vector<PixelPoint> out;
  const std::size_t n = std::min(x.size(), y.size());
  if (n == 0) return out;
  out.reserve(std::min<std::size_t>(n, 8192));
  // the current run: its column and its first, lowest, highest and last points by index
  std::array<std::pair<std::size_t, PixelPoint>, 4> keep{};
  auto& lo = keep[1];
  auto& hi = keep[2];
  auto& last = keep[3];
  double column = 0;
  // emit the kept points of a run once each, in the order they came
  auto close_run = [&] {
    auto sorted = keep;
    std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t j = 0; j < sorted.size(); ++j)
      if (j == 0 || sorted[j].first != sorted[j - 1].first) out.push_back(sorted[j].second);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const PixelPoint p = map(x[i], y[i]);
    const double c = std::floor(p.x);
    if (i > 0 && c == column) {
      if (p.y < lo.second.y) lo = {i, p};
      if (p.y > hi.second.y) hi = {i, p};
      last = {i, p};
      continue;
    }
    if (i > 0) close_run();
    column = c;
    for (auto& k : keep) k = {i, p};
  }
  close_run();
  return out;
}

} // namespace rig::plot
