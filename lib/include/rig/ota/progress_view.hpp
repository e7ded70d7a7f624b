#pragma once
// ota-push's progress on a terminal: one line per target (its stage, a bar of the bytes the board
// has, the rate), redrawn in place at most ten times a second; nothing at all when disabled (a
// pipe, a log file, --json).
#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace rig::ota {

struct ProgressRow {
  std::string name;
  std::string stage;
  std::uint64_t have = 0;  //!< bytes the board has
  std::uint64_t total = 0; //!< the image's bytes
  double seconds = 0;      //!< since its first request
};

class ProgressView {
 public:
  ProgressView(std::ostream& err, bool enabled) : err_(err), enabled_(enabled) {}
  //! Draws `rows` (over the last drawing) unless one was drawn less than 0.1 s ago; `force`: now.
  void draw(const std::vector<ProgressRow>& rows, bool force = false);

 private:
  std::ostream& err_;
  bool enabled_;
  std::size_t drawn_ = 0;
  std::chrono::steady_clock::time_point last_{};
};

//! One row as drawn: "leg1.joint2  sending    [########............]  40%   11.2 kB/s".
std::string progress_line(const ProgressRow& row);

} // namespace rig::ota
