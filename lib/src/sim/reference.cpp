#include "rig/sim/reference.hpp"

#include <fmt/format.h>

namespace rig::sim {

ReferenceStream::ReferenceStream(io::CsvReader& reader) : reader_(reader) {
  col_t_ = reader_.require("t");
  const char* names[6] = {"x", "y", "theta", "vx", "vy", "omega"};
  for (int i = 0; i < 6; ++i) cols_[i] = reader_.require(names[i]);
  reader_.require_increasing(col_t_);
  if (!reader_.next()) fail_data("the reference has no rows: expected at least one", Where{reader_.name()});
  t0_ = reader_[col_t_];
  tb_ = 0;
  for (int i = 0; i < 6; ++i) b_[i] = reader_[cols_[i]];
  have_b_ = true;
  ta_ = tb_;
  for (int i = 0; i < 6; ++i) a_[i] = b_[i];
}

bool ReferenceStream::advance() {
  if (!reader_.next()) return false;
  ta_ = tb_;
  for (int i = 0; i < 6; ++i) a_[i] = b_[i];
  tb_ = reader_[col_t_] - t0_;
  for (int i = 0; i < 6; ++i) b_[i] = reader_[cols_[i]];
  return true;
}

bool ReferenceStream::at(double t, double (&s)[6]) {
  // move the window [ta, tb] forward until it holds t
  while (t > tb_) {
    if (!have_b_ || !advance()) {
      have_b_ = false;
      return false;
    }
  }
  const double span = tb_ - ta_;
  const double w = span > 0 ? (t - ta_) / span : 1.0;
  for (int i = 0; i < 6; ++i) s[i] = a_[i] + (w < 0 ? 0.0 : w) * (b_[i] - a_[i]);
  return true;
}

} // namespace rig::sim
