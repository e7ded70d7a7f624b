#pragma once
// bus-send stream: a table played as the main board's timed stream (mainboard/timed_stream.hpp).
// Twists are t, v, vn, omega; the legs' references are t and per leg l = 0..3 leg<l>_steer and
// leg<l>_wheel (rim, m/s), with leg<l>_theta1 and leg<l>_theta2 when the table has them (else each
// joint keeps its posture). The table is read whole and checked first; its rows go ahead of the
// main board's clock by a lead, each sent until answered, keep-alives between them.
#include <array>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "rig/bus/link_client.hpp"

namespace rig::bus {

struct StreamTable {
  bool joints = false; //!< the legs' references; else twists
  struct Row {
    std::uint32_t t_us = 0;       //!< from the first row
    std::array<double, 16> v = {}; //!< twist: v, vn, omega; joints: per leg steer, wheel, theta1, theta2
  };
  std::vector<Row> rows;
  [[nodiscard]] std::size_t values() const { return joints ? 16 : 3; }
};

//! Reads the table at `path` ("-": `in`) for `mode` ("twist", "joints", or "" to tell by the
//! columns: a table with both kinds is then refused), rows put in between where two are more than
//! `max_gap_us` apart (the main board is linear between rows, so what it drives is the table's, and
//! no gap outlasts its watchdog). Data errors (65) name the file, line and column.
StreamTable read_stream_table(const std::string& mode, const std::string& path, std::istream& in, std::uint32_t max_gap_us);

struct StreamOutcome {
  std::size_t rows = 0;
  double duration_s = 0;
  std::uint16_t late = 0; //!< rows that reached the board after their time
};

//! Plays `table` to the main board `lead_s` ahead of its clock; returns when the board has driven
//! the last row (by its clock as last reported, and the wall time since).
StreamOutcome play_stream(LinkClient& main, const StreamTable& table, double lead_s);

} // namespace rig::bus
