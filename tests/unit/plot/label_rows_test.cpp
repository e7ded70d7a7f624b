// Labels along a line: inside its ends, beside their anchors, never overlapping in a row.
#include <doctest/doctest.h>

#include <random>

#include "rig/plot/label_rows.hpp"
#include "support/seed.hpp"

using namespace rig::plot;

namespace {

// every placed label inside [lo, hi] and apart from the others in its row by `gap`
void check_apart(const std::vector<LabelWant>& w, const std::vector<LabelPlace>& p, double lo, double hi, double gap) {
  REQUIRE(p.size() == w.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i].row < 0) continue;
    INFO("label " << i << " at " << p[i].left << " row " << p[i].row);
    CHECK(p[i].left >= lo);
    CHECK(p[i].left + w[i].width <= hi + 1e-9);
    for (std::size_t j = 0; j < i; ++j) {
      if (p[j].row != p[i].row) continue;
      const bool apart = p[i].left >= p[j].left + w[j].width + gap - 1e-9 || p[j].left >= p[i].left + w[i].width + gap - 1e-9;
      CHECK(apart);
    }
  }
}

} // namespace

TEST_CASE("a label starts right of its anchor, or ends left of it at the right end") {
  const std::vector<LabelWant> w{{100, 50}, {390, 50}, {400, 50}};
  const auto p = place_labels(w, 0, 400, 3, 2);
  CHECK(p[0].left == 102);
  CHECK(p[0].row == 0);
  CHECK(p[1].left == 390 - 2 - 50); // would pass 400
  CHECK(p[1].row == 0);
  CHECK(p[2].row == 1); // the same place is taken: stacked
  CHECK(p[2].left == 400 - 2 - 50);
  CHECK(rows_used(p) == 2);
}

TEST_CASE("labels crowded together stack into rows, and those with no room are left out") {
  std::vector<LabelWant> w;
  for (int i = 0; i < 10; ++i) w.push_back({200.0 + i, 80});
  const auto p = place_labels(w, 0, 400, 3, 3);
  int placed = 0;
  for (const auto& q : p) placed += q.row >= 0;
  CHECK(placed == 3);
  check_apart(w, p, 0, 400, 3);
  // a label wider than the line is left out
  CHECK(place_labels({{10, 500}}, 0, 400, 3, 3)[0].row == -1);
}

TEST_CASE("random labels are inside the line and never overlap") {
  std::mt19937_64 rng(rig::test::seed());
  std::uniform_real_distribution<double> anchor(0, 700), width(5, 200);
  std::uniform_int_distribution<int> count(1, 30), rows(1, 4);
  for (std::size_t c = 0; c < rig::test::cases(500); ++c) {
    std::vector<LabelWant> w(static_cast<std::size_t>(count(rng)));
    for (auto& l : w) l = {anchor(rng), width(rng)};
    const int r = rows(rng);
    INFO("seed " << rig::test::seed() << " case " << c);
    const auto p = place_labels(w, 0, 700, r, 3);
    check_apart(w, p, 0, 700, 3);
    CHECK(rows_used(p) <= r);
    // the first label by anchor always finds room
    std::size_t first = 0;
    for (std::size_t i = 1; i < w.size(); ++i)
      if (w[i].anchor < w[first].anchor) first = i;
    CHECK(p[first].row == 0);
  }
}
