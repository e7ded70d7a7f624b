// Decimation per pixel column keeps each run's first, lowest, highest and last point.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "rig/plot/decimate.hpp"
#include "support/seed.hpp"

using namespace rig::plot;

namespace {

struct Run {
  double column;
  std::vector<PixelPoint> points;
};

// consecutive points in one pixel column
std::vector<Run> runs(const std::vector<PixelPoint>& pts) {
  std::vector<Run> out;
  for (const auto& p : pts) {
    const double c = std::floor(p.x);
    if (out.empty() || out.back().column != c) out.push_back({c, {}});
    out.back().points.push_back(p);
  }
  return out;
}

double min_y(const Run& r) {
  return std::min_element(r.points.begin(), r.points.end(), [](auto a, auto b) { return a.y < b.y; })->y;
}
double max_y(const Run& r) {
  return std::max_element(r.points.begin(), r.points.end(), [](auto a, auto b) { return a.y < b.y; })->y;
}

// checks the decimation of (x, y) against the points it came from
void check_decimation(const std::vector<double>& x, const std::vector<double>& y, const PixelMap& map) {
  std::vector<PixelPoint> all;
  for (std::size_t i = 0; i < x.size(); ++i) all.push_back(map(x[i], y[i]));
  const auto kept = decimate(x, y, map);
  const auto a = runs(all), k = runs(kept);
  REQUIRE(a.size() == k.size());
  CHECK(kept.size() <= 4 * a.size());
  for (std::size_t r = 0; r < a.size(); ++r) {
    CHECK(k[r].column == a[r].column);
    CHECK(min_y(k[r]) == min_y(a[r]));
    CHECK(max_y(k[r]) == max_y(a[r]));
    CHECK(k[r].points.front().y == a[r].points.front().y);
    CHECK(k[r].points.back().y == a[r].points.back().y);
  }
  // the kept points are a subsequence of the input, in order
  std::size_t j = 0;
  for (const auto& p : all)
    if (j < kept.size() && p.x == kept[j].x && p.y == kept[j].y) ++j;
  CHECK(j == kept.size());
}

} // namespace

TEST_CASE("a long time series keeps every run's extremes, first and last point") {
  std::mt19937_64 rng(rig::test::seed());
  std::uniform_real_distribution<double> unit(0, 1);
  for (std::size_t c = 0; c < rig::test::cases(20); ++c) {
    const std::size_t n = 1000 + static_cast<std::size_t>(unit(rng) * 20000);
    std::vector<double> x(n), y(n);
    double t = 0;
    for (std::size_t i = 0; i < n; ++i) {
      t += unit(rng) * 0.01;
      x[i] = t;
      y[i] = std::sin(t) + (unit(rng) < 0.001 ? 50 * unit(rng) : 0.1 * unit(rng)); // rare spikes
    }
    INFO("seed " << rig::test::seed() << " case " << c);
    const PixelMap map{0, 30, 600 / t, 0, 500, -40};
    check_decimation(x, y, map);
    // a monotonic series comes down to at most four points per column
    CHECK(decimate(x, y, map).size() <= 4 * 601);
  }
}

TEST_CASE("a single spike in a million points survives") {
  const std::size_t n = 1'000'000;
  std::vector<double> x(n), y(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) x[i] = static_cast<double>(i);
  y[654'321] = 1;
  const PixelMap map{0, 0, 800.0 / n, 0, 100, -50};
  const auto kept = decimate(x, y, map);
  CHECK(kept.size() < 4 * 800);
  CHECK(std::count_if(kept.begin(), kept.end(), [](const PixelPoint& p) { return p.y == 50; }) == 1);
}

TEST_CASE("a path that turns back still keeps each run's extremes") {
  std::mt19937_64 rng(rig::test::seed() + 1);
  std::normal_distribution<double> step(0, 1);
  std::vector<double> x(5000), y(5000);
  for (std::size_t i = 1; i < x.size(); ++i) x[i] = x[i - 1] + step(rng) * 0.3, y[i] = y[i - 1] + step(rng);
  check_decimation(x, y, PixelMap{0, 400, 1, 0, 300, -1});
}

TEST_CASE("short inputs come back whole") {
  CHECK(decimate(std::vector<double>{}, std::vector<double>{}, PixelMap{}).empty());
  const std::vector<double> x{0, 10, 20}, y{1, 2, 3};
  CHECK(decimate(x, y, PixelMap{}).size() == 3);
}
