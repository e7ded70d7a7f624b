#pragma once
// The main board's telemetry records (mainboard/telemetry_record.hpp) as a CSV log with the design
// document's column names, ready for log-plot: t (the main board's clock, s), host_t (when the
// host received it, s from the recording's start), the pose and twists, then per leg steer,
// wheel, theta1, theta2, the boards' states and when each state reached the main board.
#include <chrono>
#include <cstdint>
#include <ostream>

#include "rig/io/csv.hpp"
#include "rigfw/frame.hpp"

namespace rig::bus {

class TelemetryLog {
 public:
  //! `live`: every row flushed as it is written. The header goes out with the first row (or at
  //! finish), so a recording the board never answered writes nothing.
  TelemetryLog(std::ostream& out, bool live);
  //! A frame from the main board: a telemetry record becomes a row; anything else is not counted.
  void frame(const rigfw::FrameHeader& h, const std::uint8_t* payload);
  void finish();
  [[nodiscard]] std::uint64_t rows() const { return rows_; }
  [[nodiscard]] std::uint64_t missed() const { return missed_; }

 private:
  void header();
  io::CsvWriter csv_;
  bool headed_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::uint64_t rows_ = 0, missed_ = 0;
  std::uint16_t last_seq_ = 0;
};

} // namespace rig::bus
