// bus-send stream (board_stream.hpp).
#include "board_stream.hpp"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "payload_bytes.hpp"
#include "rig/io/csv.hpp"
#include "rig/io/error.hpp"
#include "rig/io/files.hpp"

namespace rig::bus {

namespace {

using Clock = std::chrono::steady_clock;
using rigfw::MessageId;
constexpr std::size_t absent = std::numeric_limits<std::size_t>::max();

// the table's rows, a row at a time, times from the first row, rows in between where two are
// more than max_gap apart (on the line through both: linear interpolation)
class RowParser {
 public:
  RowParser(io::CsvReader& reader, bool joints, std::uint32_t max_gap_us) : r_(reader), max_gap_us_(max_gap_us) {
    ct_ = r_.require("t");
    if (joints) {
      for (int l = 0; l < 4; ++l) {
        cols_.push_back(r_.require(fmt::format("leg{}_steer", l)));
        cols_.push_back(r_.require(fmt::format("leg{}_wheel", l)));
        for (const char* j : {"theta1", "theta2"}) cols_.push_back(r_.find(fmt::format("leg{}_{}", l, j)).value_or(absent));
      }
    } else {
      cols_ = {r_.require("v"), r_.require("vn"), r_.require("omega")};
    }
    r_.require_increasing(ct_);
  }

  // the next input row and those put before it; false at the end of the input
  bool next(std::vector<StreamRow>& out) {
    if (!r_.next()) {
      if (first_) fail_data("the table has no rows: expected at least one", Where{r_.name()});
      return false;
    }
    if (first_) t0_ = r_[ct_];
    const double t = r_[ct_] - t0_;
    if (t > 2000) fail_data("a table longer than 2000 s: expected one the main board's stream clock (an int32 of microseconds) can time", r_.where(ct_));
    StreamRow row;
    row.t_us = static_cast<std::uint32_t>(std::llround(t * 1e6));
    for (std::size_t k = 0; k < cols_.size(); ++k) {
      if (cols_[k] == absent) {
        row.v[k] = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      row.v[k] = r_[cols_[k]];
      // the boards take binary32: a value past its range would reach them as infinite
      if (std::abs(row.v[k]) > std::numeric_limits<float>::max())
        fail_data(fmt::format("{} is {}: expected a number a float can hold (|x| <= 3.4e38)", r_.columns()[cols_[k]], row.v[k]), r_.where(cols_[k]));
    }
    if (!first_) {
      if (row.t_us <= prev_.t_us) fail_data("t less than a microsecond after the row before: expected rows at least 1 us apart", r_.where(ct_));
      const std::uint32_t gap = row.t_us - prev_.t_us;
      const std::uint32_t parts = (gap + max_gap_us_ - 1) / max_gap_us_;
      for (std::uint32_t k = 1; k < parts; ++k) {
        const double w = double(k) / parts;
        StreamRow m;
        m.t_us = prev_.t_us + static_cast<std::uint32_t>(std::llround(w * gap));
        for (std::size_t c = 0; c < cols_.size(); ++c) m.v[c] = prev_.v[c] + w * (row.v[c] - prev_.v[c]);
        out.push_back(m);
      }
    }
    out.push_back(row);
    prev_ = row;
    first_ = false;
    return true;
  }

 private:
  io::CsvReader& r_;
  std::uint32_t max_gap_us_;
  std::size_t ct_ = 0;
  std::vector<std::size_t> cols_;
  double t0_ = 0;
  StreamRow prev_;
  bool first_ = true;
};

} // namespace

// the rows read so far, shared with a live input's reading thread
struct StreamSource::Shared {
  std::mutex m;
  std::deque<StreamRow> rows;
  bool ended = false;
  std::exception_ptr error;
};

StreamSource::StreamSource(const std::string& mode, const std::string& path, std::istream& in_stream, std::uint32_t max_gap_us)
    : shared_(std::make_shared<Shared>()) {
  auto input = std::make_shared<io::Input>(path, in_stream);
  auto reader = std::make_shared<io::CsvReader>(input->stream(), input->name());
  const bool has_twist = reader->find("v").has_value(), has_joints = reader->find("leg0_steer").has_value();
  if (mode.empty()) {
    if (has_twist && has_joints)
      fail_data("the table has both a body twist (v) and the legs' references (leg0_steer): name the one to stream, stream twist or stream joints",
                Where{input->name()});
    joints_ = has_joints;
  } else {
    joints_ = mode == "joints";
  }
  auto parser = std::make_shared<RowParser>(*reader, joints_, max_gap_us);
  if (input->is_regular_file()) {
    // whole from the start: every row read and checked now
    std::vector<StreamRow> rows;
    while (parser->next(rows)) {}
    shared_->rows.assign(rows.begin(), rows.end());
    shared_->ended = true;
    return;
  }
  // live: the rows as they come, on a thread that owns what it reads (it is left to finish or to
  // end with the process when the stream is given up while its producer still runs)
  std::thread([shared = shared_, input, reader, parser] {
    try {
      std::vector<StreamRow> rows;
      for (;;) {
        rows.clear();
        const bool more = parser->next(rows);
        const std::lock_guard lock(shared->m);
        shared->rows.insert(shared->rows.end(), rows.begin(), rows.end());
        if (!more) {
          shared->ended = true;
          return;
        }
      }
    } catch (...) {
      const std::lock_guard lock(shared->m);
      shared->error = std::current_exception();
      shared->ended = true;
    }
  }).detach();
}

StreamSource::~StreamSource() = default;

bool StreamSource::next(StreamRow& row, bool& ended) {
  const std::lock_guard lock(shared_->m);
  if (!shared_->rows.empty()) {
    row = shared_->rows.front();
    shared_->rows.pop_front();
    ended = false;
    return true;
  }
  if (shared_->error) std::rethrow_exception(shared_->error);
  ended = shared_->ended;
  return false;
}

namespace {

// the robot stopped: a zero twist ends whatever stream the main board drives
void stop_robot(LinkClient& main) {
  std::vector<std::uint8_t> p;
  for (int k = 0; k < 3; ++k) payload::put_f32(p, 0.0);
  try {
    (void)main.call(MessageId::body_twist, p, "stream: the stop after a bad row");
  } catch (const Error&) {
    // the bad row's error is the one to report; the main board's watchdog stops the robot anyway
  }
}

} // namespace

StreamOutcome play_stream(LinkClient& main, StreamSource& source, double lead_s) {
  const auto lead_us = static_cast<std::int64_t>(lead_s * 1e6);
  const MessageId id = source.joints() ? MessageId::joint_stream : MessageId::twist_stream;
  constexpr std::size_t capacity = 32; // the main board's queue (mainboard/timed_stream.hpp)
  std::int32_t board_us = 0;           // the board's stream clock at its last answer
  std::uint16_t late = 0;
  std::size_t sent = 0;
  std::deque<std::uint32_t> held; // the times of the rows the board may still hold
  std::uint32_t last_t = 0;
  auto answered = Clock::now(), last_frame = Clock::now();
  // the board's stream clock now, from its last answer and the wall time since
  const auto estimate = [&] { return board_us + std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - answered).count(); };
  const auto keep_alive = [&] {
    if (Clock::now() - last_frame < std::chrono::milliseconds(100)) return;
    main.send(MessageId::keep_alive, {});
    last_frame = Clock::now();
  };
  // a row goes once the one after it has come (or the table has ended: it is the last)
  StreamRow row, after;
  bool have_row = false, have_after = false, ended = false;
  try {
    for (;;) {
      if (!have_row) have_row = source.next(row, ended);
      if (have_row && !have_after && !ended) have_after = source.next(after, ended);
      if (!have_row && ended) break;
      const std::int64_t now = estimate();
      // the board drops a row once the next one's time has come
      while (held.size() >= 2 && static_cast<std::int64_t>(held[1]) <= now) held.pop_front();
      const bool needed = sent > 0 && static_cast<std::int64_t>(last_t) <= now; // the board has no row after its clock
      const bool ready = have_row && (have_after || ended);
      if (ready && held.size() < capacity && (sent == 0 || needed || static_cast<std::int64_t>(row.t_us) <= now + lead_us)) {
        const bool last = !have_after;
        std::vector<std::uint8_t> p;
        payload::put_u32(p, row.t_us);
        for (std::size_t c = 0; c < source.values(); ++c) payload::put_f32(p, row.v[c]);
        p.push_back(static_cast<std::uint8_t>((sent == 0 ? 1 : 0) | (last ? 2 : 0)));
        rigfw::Fault refusal = rigfw::Fault::none;
        const LinkReply r = main.call(id, p, fmt::format("stream: row {}", sent + 1), refusal);
        last_frame = Clock::now();
        if (refusal == rigfw::Fault::queue_full) {
          // the board's clock runs slower than the host thought: this row again a little later
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
          continue;
        }
        if (refusal != rigfw::Fault::none)
          throw Error(Exit::failed, fmt::format("stream: row {}: the main board refused it: {}{}", sent + 1, rigfw::fault_name(refusal),
                                                refusal == rigfw::Fault::no_stream ? " (an emergency stop, or its host watchdog, ended the stream)" : ""));
        if (r.id != MessageId::stream_state || r.payload.size() != 7) throw Error(Exit::failed, "stream: not a stream_state answer");
        board_us = static_cast<std::int32_t>(payload::get_u32(r.payload, 0));
        late = payload::get_u16(r.payload, 5);
        answered = last_frame;
        held.push_back(row.t_us);
        last_t = row.t_us;
        ++sent;
        row = after;
        have_row = have_after;
        have_after = false;
        if (last) break;
        continue;
      }
      // nothing due: a keep-alive when the link has been quiet for 100 ms, else a short sleep
      keep_alive();
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
  } catch (const Error& e) {
    if (e.code() == Exit::data && sent > 0) stop_robot(main);
    throw;
  }
  // the last rows driven: their time on the board's clock, the link kept alive meanwhile
  while (estimate() < static_cast<std::int64_t>(last_t)) {
    keep_alive();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return {sent, last_t / 1e6, late};
}

} // namespace rig::bus
