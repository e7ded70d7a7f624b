#include "rig/sim/reference.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace rig::sim {

Reference::Reference(io::CsvReader& reader) {
  // every check of the reader runs on every row here, so a bad last row fails before the log
  const std::size_t col_t = reader.require("t");
  const char* names[6] = {"x", "y", "theta", "vx", "vy", "omega"};
  std::size_t cols[6];
  for (int i = 0; i < 6; ++i) cols[i] = reader.require(names[i]);
  reader.require_increasing(col_t);
  while (reader.next()) {
    t_.push_back(reader[col_t]);
    std::array<double, 6> s{};
    for (int i = 0; i < 6; ++i) s[static_cast<std::size_t>(i)] = reader[cols[i]];
    s_.push_back(s);
  }
  if (t_.empty()) fail_data("the reference has no rows: expected at least one", Where{reader.name()});
  comments_ = reader.comments();
}

bool Reference::at(double t, double (&s)[6]) const {
  // on the reference's own axis; a tick a rounding error past a row is on it
  const double tr = t_.front() + t;
  if (tr > t_.back() + reference_time_tolerance_s) return false;
  if (tr <= t_.front() + reference_time_tolerance_s) {
    std::copy(s_.front().begin(), s_.front().end(), s);
    return true;
  }
  // the first row after tr, and the one before it
  const auto hi = std::upper_bound(t_.begin(), t_.end(), tr);
  if (hi == t_.end() || *(hi - 1) >= tr - reference_time_tolerance_s) {
    const auto& row = s_[static_cast<std::size_t>(hi - t_.begin() - 1)];
    std::copy(row.begin(), row.end(), s);
    return true;
  }
  const auto b = static_cast<std::size_t>(hi - t_.begin());
  const auto a = b - 1;
  const double w = (tr - t_[a]) / (t_[b] - t_[a]);
  for (std::size_t i = 0; i < 6; ++i) s[i] = s_[a][i] + w * (s_[b][i] - s_[a][i]);
  return true;
}

std::int64_t Reference::ticks(double period_s) const {
  // k * period <= duration within the tolerance: floor, then one more for k = 0
  return static_cast<std::int64_t>(std::floor((duration_s() + reference_time_tolerance_s) / period_s)) + 1;
}

} // namespace rig::sim
