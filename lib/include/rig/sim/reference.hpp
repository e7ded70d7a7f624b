#pragma once
// The reference trajectory, streamed from gen-trajectory's CSV (columns t, x, y, theta, vx, vy,
// omega found by name; others ignored) and interpolated linearly for the board.
#include "rig/io/csv.hpp"

namespace rig::sim {

class ReferenceStream {
 public:
  //! Checks the columns and reads the first row; an empty table is a data error.
  explicit ReferenceStream(io::CsvReader& reader);
  //! The reference at `t_s` seconds after the first row; false once past the last row. Times
  //! must not decrease from call to call (the board asks in order).
  bool at(double t_s, double (&state)[6]);

 private:
  bool advance();
  io::CsvReader& reader_;
  std::size_t col_t_, cols_[6];
  double t0_ = 0;
  double ta_ = 0, tb_ = 0, a_[6] = {}, b_[6] = {};
  bool have_b_ = false;
};

} // namespace rig::sim
