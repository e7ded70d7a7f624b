#pragma once
// The reference trajectory from gen-trajectory's CSV (columns t, x, y, theta, vx, vy, omega found
// by name; others ignored), read whole before the run like the board's stored trajectory, and
// interpolated linearly for the board.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "rig/io/csv.hpp"

namespace rig::sim {

//! Two times closer than this are the same instant (a row's t against a tick's k * period).
constexpr double reference_time_tolerance_s = 1e-9;

class Reference {
 public:
  //! Reads and checks every row (columns, numbers, NaN, t strictly increasing); an empty table
  //! is a data error. Every error is raised here, before a run writes anything.
  explicit Reference(io::CsvReader& reader);

  //! The reference `t_s` seconds after the first row, linear between rows; false past the last
  //! row. A time within reference_time_tolerance_s of a row is on that row.
  bool at(double t_s, double (&state)[6]) const;
  //! t of the first row: where the reference's own time axis starts.
  [[nodiscard]] double t0_s() const { return t_.front(); }
  //! t of the last row minus t of the first.
  [[nodiscard]] double duration_s() const { return t_.back() - t_.front(); }
  //! How many ticks k = 0, 1, ... of `period_s` fall on the reference (k * period <= duration):
  //! the board commands that many samples, the last one at k = ticks - 1.
  [[nodiscard]] std::int64_t ticks(double period_s) const;
  [[nodiscard]] std::size_t rows() const { return t_.size(); }
  //! The '#' lines of the input, for the log's provenance.
  [[nodiscard]] const std::vector<std::string>& comments() const { return comments_; }

 private:
  std::vector<double> t_;                  // t as read
  std::vector<std::array<double, 6>> s_;   // x, y, theta, vx, vy, omega
  std::vector<std::string> comments_;
};

} // namespace rig::sim
