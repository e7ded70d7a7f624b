// The main board's telemetry as CSV (telemetry_log.hpp).
#include "telemetry_log.hpp"

#include <cstdlib>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "mainboard/telemetry_record.hpp"
#include "rigfw/bus_address.hpp"
#include "rigfw/message_ids.hpp"

namespace rig::bus {

namespace {
// a float on the wire as the double of its shortest decimal text (0.69745678, not 0.6974567770957947)
double decimal(float v) { return std::strtod(fmt::format("{}", v).c_str(), nullptr); }
} // namespace

TelemetryLog::TelemetryLog(std::ostream& out, bool live) : csv_(out, io::CsvWriter::Options{0, 32u << 20, live, false}) {}

void TelemetryLog::finish() {
  header();
  csv_.finish();
}

void TelemetryLog::header() {
  if (headed_) return;
  headed_ = true;
  std::vector<std::string> names{"t", "host_t", "x", "y", "theta", "v", "vn", "omega", "v_ref", "vn_ref", "omega_ref", "drive", "fault_stop"};
  for (int l = 0; l < mainboard::wheel_leg_count; ++l) {
    for (const char* c : {"steer", "wheel", "theta1", "theta2", "board0", "board1", "board2", "board0_t", "board1_t", "board2_t"})
      names.push_back(fmt::format("leg{}_{}", l, c));
  }
  csv_.header(names);
}

void TelemetryLog::frame(const rigfw::FrameHeader& h, const std::uint8_t* payload) {
  mainboard::TelemetryRecord r;
  if (h.src != rigfw::main_board_address || h.msg_id != static_cast<std::uint8_t>(rigfw::MessageId::telemetry) ||
      !mainboard::get_telemetry(payload, h.len, r))
    return;
  header();
  // records the link lost, by their sequence numbers (0 is never one)
  if (rows_ > 0) missed_ += static_cast<std::uint16_t>(h.seq - last_seq_ - 1) - (h.seq < last_seq_ ? 1 : 0);
  last_seq_ = h.seq;
  const double host_t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::vector<double> row{r.board_us / 1e6, host_t};
  for (float v : r.pose) row.push_back(decimal(v));
  for (float v : r.twist) row.push_back(decimal(v));
  for (float v : r.twist_ref) row.push_back(decimal(v));
  row.push_back(r.drive);
  row.push_back(r.fault_stop);
  for (const auto& l : r.leg) {
    for (float v : {l.steer, l.wheel, l.theta1, l.theta2}) row.push_back(decimal(v));
    for (std::uint8_t s : l.state) row.push_back(s);
    for (std::uint32_t t : l.at_us) row.push_back(t / 1e6);
  }
  csv_.row(row);
  ++rows_;
}

} // namespace rig::bus
