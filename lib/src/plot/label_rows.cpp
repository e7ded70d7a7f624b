// Labels along a line (label_rows.hpp): a greedy placement, left to right, row by row.
#include "rig/plot/label_rows.hpp"

#include <algorithm>
#include <numeric>

namespace rig::plot {

std::vector<LabelPlace> place_labels(const std::vector<LabelWant>& labels, double lo, double hi, int max_rows, double gap) {
  std::vector<LabelPlace> out(labels.size());
  std::vector<std::size_t> order(labels.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return labels[a].anchor < labels[b].anchor; });
  // where each row is free again, left to right
  std::vector<double> free_from(static_cast<std::size_t>(std::max(0, max_rows)), lo);
  for (const std::size_t i : order) {
    const auto& want = labels[i];
    if (want.width > hi - lo) continue; // cannot fit at all
    // right of the anchor, or left of it near the right end; inside [lo, hi] either way
    double left = want.anchor + gap;
    if (left + want.width > hi) left = want.anchor - gap - want.width;
    left = std::clamp(left, lo, hi - want.width);
    for (std::size_t r = 0; r < free_from.size(); ++r) {
      if (left < free_from[r]) continue;
      out[i] = {left, static_cast<int>(r)};
      free_from[r] = left + want.width + gap;
      break;
    }
  }
  return out;
}

int rows_used(const std::vector<LabelPlace>& places) {
  int rows = 0;
  for (const auto& p : places) rows = std::max(rows, p.row + 1);
  return rows;
}

} // namespace rig::plot
