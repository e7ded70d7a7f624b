// ota-push status, reboot and confirm (rig/ota/commands.hpp): one request to every target at once, the
// answers listed when all have come.
#include <chrono>
#include <ostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "board_jobs.hpp"
#include "rig/io/error.hpp"
#include "rig/ota/board_slots.hpp"
#include "rig/ota/bus_push.hpp"
#include "rig/ota/commands.hpp"

namespace rig::ota {

namespace {

// `id` to every target at once; each one's outcome, in the targets' order
std::vector<bus::LinkOutcome> ask_all(bus::LinkGroup& group, const std::vector<bus::BoardTarget>& targets, rigfw::MessageId id) {
  for (const auto& t : targets) group.start(t.address, id, {});
  std::vector<bus::LinkOutcome> got(targets.size());
  while (group.busy())
    for (bus::LinkOutcome& o : group.poll(bus::Millis(200)))
      for (std::size_t k = 0; k < targets.size(); ++k)
        if (targets[k].address == o.peer) got[k] = std::move(o);
  return got;
}

// the same over a port of its own
std::vector<bus::LinkOutcome> ask_all(const RobotLink& link, const std::vector<bus::BoardTarget>& targets, rigfw::MessageId id) {
  const auto transport = open_robot(link);
  bus::LinkGroup group(*transport, link_options(link));
  return ask_all(group, targets, id);
}

std::string why_not(const bus::LinkOutcome& o) {
  if (o.kind == bus::LinkOutcome::Kind::refused) return fmt::format("refused: {}", rigfw::fault_name(o.fault));
  if (o.kind == bus::LinkOutcome::Kind::lost) return "no answer";
  return "an answer that is not ota_slots";
}

} // namespace

namespace {

// ota_status's answers listed (rig.ota-status/1 with --json); the number of boards that gave none
int list_slots(const std::vector<bus::BoardTarget>& targets, const std::vector<bus::LinkOutcome>& got, bool json, const io::Streams& streams) {
  int failed = 0;
  nlohmann::ordered_json doc;
  doc["schema"] = "rig.ota-status/1";
  doc["boards"] = nlohmann::ordered_json::array();
  std::string table = fmt::format("{:<12} {:<13} {:<8} {:<10} {}\n", "board", "phase", "running", "secondary", "self-test");
  for (std::size_t k = 0; k < targets.size(); ++k) {
    BoardSlots s;
    const bool ok = got[k].kind == bus::LinkOutcome::Kind::answered && got[k].reply.id == rigfw::MessageId::ota_slots && read_slots(got[k].reply.payload, s);
    nlohmann::ordered_json b;
    b["board"] = targets[k].name;
    if (!ok) {
      ++failed;
      streams.err << fmt::format("ota-push: {}: {}\n", targets[k].name, why_not(got[k]));
      b["error"] = why_not(got[k]);
      table += fmt::format("{:<12} {}\n", targets[k].name, why_not(got[k]));
    } else {
      std::string test = rigfw::self_test_state_name(s.self_test);
      if (s.self_test == rigfw::SelfTestState::failed) test += fmt::format(" ({})", rigfw::self_test_failure_name(s.failure));
      b["phase"] = phase_name(s.phase);
      b["running"] = slot_text(s.primary);
      b["secondary"] = slot_text(s.secondary);
      b["self_test"] = rigfw::self_test_state_name(s.self_test);
      if (s.self_test == rigfw::SelfTestState::failed) b["self_test_failure"] = rigfw::self_test_failure_name(s.failure);
      table += fmt::format("{:<12} {:<13} {:<8} {:<10} {}\n", targets[k].name, phase_name(s.phase), slot_text(s.primary), slot_text(s.secondary), test);
    }
    doc["boards"].push_back(std::move(b));
  }
  if (json) streams.out << doc.dump(2) << '\n';
  else streams.out << table;
  return failed;
}

} // namespace

int ota_push_status(const RobotLink& o, const io::Streams& streams) {
  if (o.targets.empty()) fail_usage("name the boards: 'leg*.joint*', leg1.joint2, ...");
  const auto targets = leg_board_targets(o.targets);
  return list_slots(targets, ask_all(o, targets, rigfw::MessageId::ota_status), o.json, streams) > 0 ? 1 : 0;
}

int ota_push_reboot(const RobotLink& o, double boot_wait_s, const io::Streams& streams) {
  if (o.targets.empty()) fail_usage("name the boards to reboot: 'leg*.joint*', leg1.joint2, ...");
  const auto targets = leg_board_targets(o.targets);
  const auto transport = open_robot(o);
  bus::LinkGroup group(*transport, link_options(o));
  std::vector<bus::LinkOutcome> got = ask_all(group, targets, rigfw::MessageId::ota_reboot);
  for (std::size_t k = 0; k < targets.size(); ++k)
    if (got[k].kind == bus::LinkOutcome::Kind::refused)
      fail_operation(fmt::format("{}: the board refused the reboot: {}{}", targets[k].name, rigfw::fault_name(got[k].fault),
                                 got[k].fault == rigfw::Fault::refused_in_state ? " (it is running: bus-send estop first)" : ""));
  // each board's status once it is back from its bootloader (a swap stalls it for seconds)
  using Clock = std::chrono::steady_clock;
  const auto give_up = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(boot_wait_s));
  std::vector<bool> back(targets.size(), false);
  for (;;) {
    for (std::size_t k = 0; k < targets.size(); ++k)
      if (!back[k] && !group.waiting(targets[k].address)) group.start(targets[k].address, rigfw::MessageId::ota_status, {});
    if (!group.busy()) break;
    for (bus::LinkOutcome& r : group.poll(bus::Millis(200)))
      for (std::size_t k = 0; k < targets.size(); ++k)
        if (targets[k].address == r.peer) {
          back[k] = r.kind != bus::LinkOutcome::Kind::lost || Clock::now() >= give_up;
          got[k] = std::move(r);
        }
  }
  return list_slots(targets, got, o.json, streams) > 0 ? 1 : 0;
}

int ota_push_confirm(const RobotLink& o, const io::Streams& streams) {
  if (o.targets.empty()) fail_usage("name the boards to confirm: 'leg*.joint*', leg1.joint2, ...");
  const auto targets = leg_board_targets(o.targets);
  const auto got = ask_all(o, targets, rigfw::MessageId::ota_confirm);
  int failed = 0;
  nlohmann::ordered_json doc;
  doc["schema"] = "rig.ota-confirm/1";
  doc["boards"] = nlohmann::ordered_json::array();
  std::string table;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    BusProgress p;
    std::string result;
    if (got[k].kind != bus::LinkOutcome::Kind::answered || !read_progress(got[k].reply.payload, p))
      result = got[k].kind == bus::LinkOutcome::Kind::refused && got[k].fault == rigfw::Fault::refused_in_state
                   ? "refused: the board is running (bus-send estop first)"
                   : why_not(got[k]);
    else if (p.status == rigfw::OtaStageStatus::ok) result = "confirmed";
    else if (p.status == rigfw::OtaStageStatus::not_on_trial) result = "not confirmed: no image on trial";
    else if (p.status == rigfw::OtaStageStatus::not_tested) result = "not confirmed: its self-test has not passed (ota-push status; a reboot reverts it)";
    else result = fmt::format("not confirmed: {}", rigfw::ota_stage_status_name(p.status));
    const bool ok = result == "confirmed";
    if (!ok) {
      ++failed;
      streams.err << fmt::format("ota-push: {}: {}\n", targets[k].name, result);
    }
    doc["boards"].push_back({{"board", targets[k].name}, {"confirmed", ok}, {"result", result}});
    table += fmt::format("{:<12} {}\n", targets[k].name, result);
  }
  if (o.json) streams.out << doc.dump(2) << '\n';
  else streams.out << table;
  return failed > 0 ? 1 : 0;
}

} // namespace rig::ota
