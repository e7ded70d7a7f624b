#pragma once
// Labels along a line (event markers above a panel): each beside its anchor, inside the line's
// ends, stacked into rows so that no two overlap.
#include <vector>

namespace rig::plot {

//! A label to place: the position it marks and its width, in px.
struct LabelWant {
  double anchor = 0;
  double width = 0;
};

//! Where a label goes: its left edge and its row (0 nearest the line), or row -1 when no row
//! had room for it.
struct LabelPlace {
  double left = 0;
  int row = -1;
};

//! Places labels within [lo, hi], in the order of their anchors: each starts `gap` right of its
//! anchor, or ends `gap` left of it when it would pass hi, and never starts before lo; it takes
//! the first of `max_rows` rows where it keeps `gap` from the labels already there.
std::vector<LabelPlace> place_labels(const std::vector<LabelWant>& labels, double lo, double hi, int max_rows, double gap);

//! The number of rows the placed labels use.
int rows_used(const std::vector<LabelPlace>& places);

} // namespace rig::plot
