#pragma once
// bus-send stream: a table played as the main board's timed stream (mainboard/timed_stream.hpp).
// Twists are t, v, vn, omega; the legs' references are t and per leg l = 0..3 leg<l>_steer and
// leg<l>_wheel (rim, m/s), with leg<l>_theta1 and leg<l>_theta2 when the table has them (else each
// joint keeps its posture). A file is read whole and checked before the port opens; a live input
// (a pipe, a terminal) has its header checked then, and its rows are read as they come, on a
// thread of their own, so `kin-solve | bus-send stream joints` drives the robot while kin-solve
// still runs. Rows go ahead of the main board's clock by a lead, each sent until answered,
// keep-alives between them.
#include <array>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>

#include "rig/bus/link_client.hpp"

namespace rig::bus {

struct StreamRow {
  std::uint32_t t_us = 0;        //!< from the first row
  std::array<double, 16> v = {}; //!< twist: v, vn, omega; joints: per leg steer, wheel, theta1, theta2
};

class StreamSource {
 public:
  //! The table at `path` ("-": `in`) for `mode` ("twist", "joints", or "" to tell by the columns:
  //! a table with both kinds is then refused), rows put in between where two are more than
  //! `max_gap_us` apart (the main board is linear between rows, so what it drives is the table's,
  //! and no gap outlasts its watchdog). Data errors (65) name the file, line and column: a file's
  //! here, a live input's rows when next() reaches them.
  StreamSource(const std::string& mode, const std::string& path, std::istream& in, std::uint32_t max_gap_us);
  ~StreamSource();
  StreamSource(const StreamSource&) = delete;
  StreamSource& operator=(const StreamSource&) = delete;

  [[nodiscard]] bool joints() const { return joints_; }
  [[nodiscard]] std::size_t values() const { return joints_ ? 16 : 3; }
  //! The next row into `row` when it has come (true); false while none has yet (`ended` false) or
  //! after the last (`ended` true). A bad row of a live input throws its data error here, in turn.
  bool next(StreamRow& row, bool& ended);

 private:
  struct Shared;
  std::shared_ptr<Shared> shared_;
  bool joints_ = false;
};

struct StreamOutcome {
  std::size_t rows = 0;
  double duration_s = 0;
  std::uint16_t late = 0; //!< rows that reached the board after their time
};

//! Plays the source's rows to the main board `lead_s` ahead of its clock; returns when the board has
//! driven the last row (by its clock as last reported, and the wall time since). A live input that
//! fails midway stops the robot (a zero twist) before its error goes on.
StreamOutcome play_stream(LinkClient& main, StreamSource& source, double lead_s);

} // namespace rig::bus
