// What ota-push's board commands share (board_jobs.hpp).
#include "board_jobs.hpp"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "rig/bus/port_name.hpp"
#include "rig/io/error.hpp"
#include "rigfw/bus_address.hpp"

namespace rig::ota {

using Clock = std::chrono::steady_clock;

std::vector<bus::BoardTarget> leg_board_targets(const std::vector<std::string>& patterns) {
  std::vector<bus::BoardTarget> found;
  for (const std::string& p : patterns) {
    const auto named = bus::board_targets(p);
    if (named.size() == 1 && named[0].address == rigfw::main_board_address)
      fail_usage("main: the main board is not updated over the air (it is flashed over its USB port); name leg boards, 'leg*.joint*'");
    for (const auto& t : named)
      if (t.address != rigfw::main_board_address &&
          std::none_of(found.begin(), found.end(), [&](const bus::BoardTarget& f) { return f.address == t.address; }))
        found.push_back(t);
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.address < b.address; });
  return found;
}

int leg_of(const bus::BoardTarget& t) { return rigfw::bus_of(t.address) - rigfw::leg_bus_first; }

std::unique_ptr<bus::Transport> open_robot(const RobotLink& link) {
  return bus::open_port_waiting(link.port, link.serial, bus::Millis(static_cast<long long>(link.timeout_s * 1000 + 0.5)), link.wait_port_s);
}

bus::LinkOptions link_options(const RobotLink& link) {
  bus::LinkOptions o;
  o.timeout = bus::Millis(static_cast<long long>(link.timeout_s * 1000 + 0.5));
  o.attempts = link.attempts;
  return o;
}

const char* result_name(BoardUpdate::Result r) {
  switch (r) {
    case BoardUpdate::Result::updated: return "updated";
    case BoardUpdate::Result::on_trial: return "on trial";
    case BoardUpdate::Result::up_to_date: return "up to date";
    case BoardUpdate::Result::failed: return "failed";
    case BoardUpdate::Result::none: break;
  }
  return "-";
}

namespace {
std::vector<ProgressRow> rows_of(const std::vector<BoardJob>& jobs, Clock::time_point now) {
  std::vector<ProgressRow> rows;
  for (const BoardJob& j : jobs) {
    ProgressRow r;
    r.name = j.target.name;
    r.stage = j.update.ended() ? result_name(j.update.result()) : j.begun ? BoardUpdate::stage_name(j.update.stage()) : "waiting";
    r.total = j.update.image_bytes();
    const bool moving = j.update.stage() == BoardUpdate::Stage::push || j.update.stage() == BoardUpdate::Stage::fetch;
    r.have = moving ? j.update.offset() : j.update.bytes_sent() > 0 ? r.total : 0;
    r.seconds = j.begun ? std::chrono::duration<double>((j.update.ended() ? j.ended : now) - j.started).count() : 0;
    rows.push_back(std::move(r));
  }
  return rows;
}
} // namespace

void drive_jobs(bus::LinkGroup& group, std::vector<BoardJob>& jobs, ProgressView& view, const std::function<void(const BoardJob&)>& changed,
                bool all_at_once) {
  // per leg (or per board), its jobs in order; the first that has not ended is its current one
  std::map<int, std::vector<std::size_t>> legs;
  for (std::size_t k = 0; k < jobs.size(); ++k) legs[all_at_once ? static_cast<int>(k) : leg_of(jobs[k].target)].push_back(k);
  std::map<std::uint8_t, std::size_t> by_address;
  for (std::size_t k = 0; k < jobs.size(); ++k) by_address[jobs[k].target.address] = k;
  std::vector<BoardUpdate::Stage> seen(jobs.size(), BoardUpdate::Stage::check);
  const auto note = [&](std::size_t k, Clock::time_point now) {
    BoardJob& j = jobs[k];
    if (j.update.ended()) j.ended = now;
    if (j.update.stage() != seen[k]) {
      seen[k] = j.update.stage();
      changed(j);
    }
  };
  for (;;) {
    const auto now = Clock::now();
    bool left = false;
    for (auto& [leg, order] : legs) {
      const auto current = std::find_if(order.begin(), order.end(), [&](std::size_t k) { return !jobs[k].update.ended(); });
      if (current == order.end()) continue;
      left = true;
      BoardJob& j = jobs[*current];
      if (group.waiting(j.target.address)) continue;
      if (!j.begun) {
        j.begun = true;
        j.started = now;
        changed(j);
      }
      if (const auto q = j.update.next(now)) group.start(j.target.address, q->id, q->payload);
    }
    if (!left) break;
    view.draw(rows_of(jobs, now));
    // a short wait when nothing is out (a status poll's pause), else until an answer
    for (const bus::LinkOutcome& o : group.poll(group.busy() ? bus::Millis(200) : bus::Millis(10))) {
      const std::size_t k = by_address.at(o.peer);
      const auto at = Clock::now();
      BoardUpdate& u = jobs[k].update;
      switch (o.kind) {
        case bus::LinkOutcome::Kind::answered: u.answered(o.reply, at); break;
        case bus::LinkOutcome::Kind::refused: u.refused(o.fault, o.detail); break;
        case bus::LinkOutcome::Kind::lost: u.lost(at); break;
      }
      note(k, at);
    }
  }
  view.draw(rows_of(jobs, Clock::now()), true);
}

} // namespace rig::ota
