// bus-send stream (board_stream.hpp).
#include "board_stream.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include <fmt/format.h>

#include "rig/io/csv.hpp"
#include "rig/io/error.hpp"
#include "rig/io/files.hpp"
#include "payload_bytes.hpp"

namespace rig::bus {

namespace {

using Clock = std::chrono::steady_clock;
using rigfw::MessageId;

// the columns each kind reads, and the ones that show a table is of the other kind
std::vector<std::size_t> twist_columns(io::CsvReader& r) { return {r.require("v"), r.require("vn"), r.require("omega")}; }
std::vector<std::size_t> joint_columns(io::CsvReader& r) {
  std::vector<std::size_t> c;
  constexpr std::size_t absent = std::numeric_limits<std::size_t>::max();
  for (int l = 0; l < 4; ++l) {
    c.push_back(r.require(fmt::format("leg{}_steer", l)));
    c.push_back(r.require(fmt::format("leg{}_wheel", l)));
    for (const char* j : {"theta1", "theta2"}) c.push_back(r.find(fmt::format("leg{}_{}", l, j)).value_or(absent));
  }
  return c;
}

} // namespace

StreamTable read_stream_table(const std::string& mode, const std::string& path, std::istream& in_stream, std::uint32_t max_gap_us) {
  io::Input in(path, in_stream);
  io::CsvReader reader(in.stream(), in.name());
  const bool has_twist = reader.find("v").has_value(), has_joints = reader.find("leg0_steer").has_value();
  StreamTable table;
  if (mode.empty()) {
    if (has_twist && has_joints)
      fail_data("the table has both a body twist (v) and the legs' references (leg0_steer): name the one to stream, stream twist or stream joints",
                Where{in.name()});
    table.joints = has_joints;
  } else {
    table.joints = mode == "joints";
  }
  const std::size_t ct = reader.require("t");
  const std::vector<std::size_t> cols = table.joints ? joint_columns(reader) : twist_columns(reader);
  reader.require_increasing(ct);
  double t0 = 0;
  while (reader.next()) {
    if (table.rows.empty()) t0 = reader[ct];
    const double t = reader[ct] - t0;
    if (t > 2000) fail_data("a table longer than 2000 s: expected one the main board's stream clock (an int32 of microseconds) can time", reader.where(ct));
    StreamTable::Row r;
    r.t_us = static_cast<std::uint32_t>(std::llround(t * 1e6));
    for (std::size_t k = 0; k < cols.size(); ++k) {
      if (cols[k] == std::numeric_limits<std::size_t>::max()) {
        r.v[k] = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      r.v[k] = reader[cols[k]];
      // the boards take binary32: a value past its range would reach them as infinite
      if (std::abs(r.v[k]) > std::numeric_limits<float>::max())
        fail_data(fmt::format("{} is {}: expected a number a float can hold (|x| <= 3.4e38)", reader.columns()[cols[k]], r.v[k]), reader.where(cols[k]));
    }
    if (!table.rows.empty()) {
      const StreamTable::Row a = table.rows.back();
      if (r.t_us <= a.t_us) fail_data("t less than a microsecond after the row before: expected rows at least 1 us apart", reader.where(ct));
      // rows in between, on the line through both (eq. of linear interpolation)
      const std::uint32_t gap = r.t_us - a.t_us;
      const std::uint32_t parts = (gap + max_gap_us - 1) / max_gap_us;
      for (std::uint32_t k = 1; k < parts; ++k) {
        const double w = double(k) / parts;
        StreamTable::Row m;
        m.t_us = a.t_us + static_cast<std::uint32_t>(std::llround(w * gap));
        for (std::size_t c = 0; c < cols.size(); ++c) m.v[c] = a.v[c] + w * (r.v[c] - a.v[c]);
        table.rows.push_back(m);
      }
    }
    table.rows.push_back(r);
  }
  if (table.rows.empty()) fail_data("the table has no rows: expected at least one", Where{in.name()});
  return table;
}

StreamOutcome play_stream(LinkClient& main, const StreamTable& table, double lead_s) {
  const auto& rows = table.rows;
  const auto lead_us = static_cast<std::int64_t>(lead_s * 1e6);
  const MessageId id = table.joints ? MessageId::joint_stream : MessageId::twist_stream;
  constexpr std::size_t capacity = 32; // the main board's queue (mainboard/timed_stream.hpp)
  std::int32_t board_us = 0;           // the board's stream clock at its last answer
  std::uint16_t late = 0;
  auto answered = Clock::now(), last_frame = Clock::now();
  // the board's stream clock now, from its last answer and the wall time since
  const auto estimate = [&] { return board_us + std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - answered).count(); };
  // the rows the board still holds of the first k sent: from the one at or before its clock on
  // (it drops a row once the next one's time has come)
  const auto queued = [&](std::size_t k, std::int64_t now) {
    std::size_t first = 0;
    while (first + 1 < k && static_cast<std::int64_t>(rows[first + 1].t_us) <= now) ++first;
    return k - first;
  };
  const auto keep_alive = [&] {
    if (Clock::now() - last_frame < std::chrono::milliseconds(100)) return;
    main.send(MessageId::keep_alive, {});
    last_frame = Clock::now();
  };
  for (std::size_t k = 0; k < rows.size();) {
    const std::int64_t now = estimate();
    const bool needed = k > 0 && static_cast<std::int64_t>(rows[k - 1].t_us) <= now; // the board has no row after its clock
    if (queued(k, now) < capacity && (k == 0 || needed || static_cast<std::int64_t>(rows[k].t_us) <= now + lead_us)) {
      std::vector<std::uint8_t> p;
      payload::put_u32(p, rows[k].t_us);
      for (std::size_t c = 0; c < table.values(); ++c) payload::put_f32(p, rows[k].v[c]);
      p.push_back(static_cast<std::uint8_t>((k == 0 ? 1 : 0) | (k + 1 == rows.size() ? 2 : 0)));
      rigfw::Fault refusal = rigfw::Fault::none;
      const LinkReply r = main.call(id, p, fmt::format("stream: row {}", k + 1), refusal);
      last_frame = Clock::now();
      if (refusal == rigfw::Fault::queue_full) {
        // the board's clock runs slower than the host thought: this row again a little later
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        continue;
      }
      if (refusal != rigfw::Fault::none)
        throw Error(Exit::failed, fmt::format("stream: row {}: the main board refused it: {}{}", k + 1, rigfw::fault_name(refusal),
                                              refusal == rigfw::Fault::no_stream ? " (an emergency stop, or its host watchdog, ended the stream)" : ""));
      if (r.id != MessageId::stream_state || r.payload.size() != 7) throw Error(Exit::failed, "stream: not a stream_state answer");
      board_us = static_cast<std::int32_t>(payload::get_u32(r.payload, 0));
      late = payload::get_u16(r.payload, 5);
      answered = last_frame;
      ++k;
      continue;
    }
    // nothing due: a keep-alive when the link has been quiet for 100 ms, else a short sleep
    keep_alive();
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  // the last rows driven: their time on the board's clock, the link kept alive meanwhile
  while (estimate() < static_cast<std::int64_t>(rows.back().t_us)) {
    keep_alive();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return {rows.size(), rows.back().t_us / 1e6, late};
}

} // namespace rig::bus
