#pragma once
// What ota-push's board commands share: the leg boards a command names, the port to the main
// board, and the loop that drives each board's update state machine (rig/ota/board_update.hpp)
// through one rig::bus::LinkGroup: over the bus one board per leg at a time, the four legs at once.
#include <chrono>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "rig/bus/board_target.hpp"
#include "rig/bus/link_group.hpp"
#include "rig/ota/board_update.hpp"
#include "rig/ota/commands.hpp"
#include "rig/ota/progress_view.hpp"

namespace rig::ota {

//! One board's update and its times.
struct BoardJob {
  bus::BoardTarget target;
  BoardUpdate update;
  std::chrono::steady_clock::time_point started{};
  std::chrono::steady_clock::time_point ended{};
  bool begun = false;
  [[nodiscard]] double seconds() const { return begun ? std::chrono::duration<double>(ended - started).count() : 0; }
};

//! The leg boards `patterns` name, each once in the robot's order; the main board, which no
//! update reaches, is a usage error when named alone and skipped in a pattern.
std::vector<bus::BoardTarget> leg_board_targets(const std::vector<std::string>& patterns);
//! The leg a board is on (its address's).
int leg_of(const bus::BoardTarget& t);

//! The port, opened (waiting for it as asked).
std::unique_ptr<bus::Transport> open_robot(const RobotLink& link);
bus::LinkOptions link_options(const RobotLink& link);

//! Runs `jobs` to their ends: each leg's boards in turn, the legs at once (`all_at_once`: every
//! board at once, as over WiFi, where the bus carries only the boards' short questions);
//! `changed` is called after each change of a job's stage; the progress drawn as they go.
void drive_jobs(bus::LinkGroup& group, std::vector<BoardJob>& jobs, ProgressView& view, const std::function<void(const BoardJob&)>& changed,
                bool all_at_once = false);

//! The result's word in the summary: updated, on trial, up to date, failed.
const char* result_name(BoardUpdate::Result r);

} // namespace rig::ota
