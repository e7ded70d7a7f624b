// One board's whole update over the bus (rig/ota/board_update.hpp).
#include "rig/ota/board_update.hpp"

#include <fmt/format.h>

#include "rig/ota/image_file.hpp"
#include "rigfw/board_state.hpp"
#include "rigfw/frame.hpp"
#include "rigfw/ota_transfer.hpp"

namespace rig::ota {

using rigfw::BootPhase;
using rigfw::MessageId;
using rigfw::SelfTestState;

namespace {
constexpr int status_attempts = 5; // unanswered status requests in a row, outside a reboot's wait
constexpr int max_reboots = 3;     // a reboot asked again when the board still had not restarted
} // namespace

const char* BoardUpdate::stage_name(Stage s) {
  switch (s) {
    case Stage::check: return "checking";
    case Stage::push: return "sending";
    case Stage::fetch: return "fetching";
    case Stage::rollback: return "rollback";
    case Stage::reboot: return "rebooting";
    case Stage::trial: return "self-test";
    case Stage::revert: return "reverting";
    case Stage::done: return "done";
    case Stage::failed: return "failed";
  }
  return "unknown";
}

BoardUpdate::BoardUpdate(std::span<const std::uint8_t> image, const rigfw::OtaHeader& header, UpdateOptions options)
    : image_(image.begin(), image.end()), goal_(header.version), options_(options) {}

BoardUpdate::BoardUpdate(UpdateOptions options) : options_(options) {}

void BoardUpdate::fail(std::string why) {
  stage_ = Stage::failed;
  result_ = Result::failed;
  message_ = std::move(why);
}

void BoardUpdate::finish(Result r, std::string what) {
  stage_ = Stage::done;
  result_ = r;
  message_ = std::move(what);
}

void BoardUpdate::go_reboot(Stage then) {
  stage_ = Stage::reboot;
  after_reboot_ = then;
  ++reboots_;
}

std::optional<BusPush::Request> BoardUpdate::next(Clock::time_point now) {
  switch (stage_) {
    case Stage::check: return BusPush::Request{MessageId::ota_status, {}};
    case Stage::push:
      if (options_.wifi) {
        // ota_fetch: the server's address, the image's size, the finish's flags, the path
        const FetchFrom& w = *options_.wifi;
        std::vector<std::uint8_t> p(w.ip.begin(), w.ip.end());
        p.resize(rigfw::ota_fetch_fixed_bytes);
        rigfw::detail::put_u16(p.data() + 4, w.port);
        rigfw::detail::put_u32(p.data() + 6, static_cast<std::uint32_t>(image_.size()));
        p[10] = static_cast<std::uint8_t>((options_.force ? rigfw::ota_finish_force : 0) | (options_.no_confirm ? rigfw::ota_finish_host_confirms : 0) |
                                          (options_.resume ? rigfw::ota_fetch_resume : 0));
        p.insert(p.end(), w.path.begin(), w.path.end());
        return BusPush::Request{MessageId::ota_fetch, std::move(p)};
      }
      return push_->next();
    case Stage::fetch:
      if (not_before_ && now < *not_before_) return std::nullopt;
      return BusPush::Request{MessageId::ota_fetch_status, {}};
    case Stage::rollback: return BusPush::Request{MessageId::ota_rollback, {}};
    case Stage::reboot: return BusPush::Request{MessageId::ota_reboot, {}};
    case Stage::trial:
    case Stage::revert:
      if (not_before_ && now < *not_before_) return std::nullopt;
      return BusPush::Request{MessageId::ota_status, {}};
    case Stage::done:
    case Stage::failed: break;
  }
  return std::nullopt;
}

void BoardUpdate::answered(const bus::LinkReply& reply, Clock::time_point now) {
  unanswered_ = 0;
  switch (stage_) {
    case Stage::check:
    case Stage::trial:
    case Stage::revert: {
      BoardSlots s;
      if (reply.id != MessageId::ota_slots || !read_slots(reply.payload, s)) return fail("the board's answer to ota_status is not its slots");
      after_status(s, now);
      return;
    }
    case Stage::push:
      if (options_.wifi) {
        BusProgress p;
        if (reply.id != MessageId::ota_progress || !read_progress(reply.payload, p)) return fail("the board's answer to ota_fetch is not its progress");
        if (p.status != rigfw::OtaStageStatus::ok) return fail(fmt::format("the board refused the fetch: {}", rigfw::ota_stage_status_name(p.status)));
        stage_ = Stage::fetch;
        not_before_ = now + options_.poll_every;
        return;
      }
      {
      BusProgress p;
      if (reply.id != MessageId::ota_progress || !read_progress(reply.payload, p)) return fail("the board's answer to the transfer is not its progress");
      push_->answered(p);
      if (push_->failed()) return fail(push_->error());
      if (push_->done()) go_reboot(Stage::trial);
      return;
      }
    case Stage::fetch: {
      if (reply.id != MessageId::ota_fetch_state || reply.payload.size() != rigfw::ota_fetch_state_bytes)
        return fail("the board's answer to ota_fetch_status is not its fetch's state");
      const std::uint8_t* q = reply.payload.data();
      fetched_.state = static_cast<rigfw::OtaFetchState>(q[0]);
      fetched_.status = static_cast<rigfw::OtaStageStatus>(q[1]);
      fetched_.next_offset = rigfw::detail::get_u32(q + 2);
      fetched_.check = static_cast<rigfw::OtaCheck>(q[6]);
      fetched_.http_status = rigfw::detail::get_u16(q + 7);
      fetched_.cuts = rigfw::detail::get_u16(q + 9);
      fetched_.body_bytes = rigfw::detail::get_u32(q + 11);
      not_before_ = now + options_.poll_every;
      if (fetched_.next_offset != progress_offset_ || !progress_at_) {
        progress_offset_ = fetched_.next_offset;
        progress_at_ = now;
      }
      if (fetched_.state == rigfw::OtaFetchState::finished) return go_reboot(Stage::trial);
      if (fetched_.state == rigfw::OtaFetchState::failed) {
        if (fetched_.check != rigfw::OtaCheck::ok) return fail(fmt::format("the board refused the image: {}", rigfw::ota_check_name(fetched_.check)));
        return fail(fmt::format("the board's fetch failed at offset {}: {} (HTTP status {})", fetched_.next_offset,
                                rigfw::ota_stage_status_name(fetched_.status), fetched_.http_status));
      }
      if (fetched_.state == rigfw::OtaFetchState::idle) return fail("the board is not fetching (it restarted?)");
      if (now - *progress_at_ >= options_.boot_wait)
        return fail(fmt::format("the board's fetch made no progress in {} s (at offset {}, {} connections cut); the board goes on trying until it restarts",
                                options_.boot_wait.count(), fetched_.next_offset, fetched_.cuts));
      return;
    }
    case Stage::rollback: {
      BusProgress p;
      if (reply.id != MessageId::ota_progress || !read_progress(reply.payload, p)) return fail("the board's answer to the rollback is not its progress");
      if (p.status == rigfw::OtaStageStatus::rejected)
        return fail(fmt::format("the board refused the rollback: the image it kept does not check ({})", rigfw::ota_check_name(p.check)));
      if (p.status != rigfw::OtaStageStatus::ok) return fail(fmt::format("the board refused the rollback: {}", rigfw::ota_stage_status_name(p.status)));
      return go_reboot(Stage::trial);
    }
    case Stage::reboot:
      // acknowledged: the board restarts; its status once it is back
      stage_ = after_reboot_;
      boot_deadline_ = now + std::chrono::duration_cast<Clock::duration>(options_.boot_wait);
      not_before_ = now + options_.poll_every;
      return;
    case Stage::done:
    case Stage::failed: return;
  }
}

void BoardUpdate::after_status(const BoardSlots& s, Clock::time_point now) {
  if (stage_ == Stage::check && image_.empty()) {
    // a rollback: to what the secondary slot kept, from an idle board
    before_ = running_ = s.primary;
    if (s.phase != BootPhase::idle) return fail(fmt::format("the board's update is {}: a rollback starts from idle", phase_name(s.phase)));
    if (!s.secondary) return fail("the board kept no previous image to roll back to");
    if (s.primary && *s.primary < *s.secondary && !options_.force)
      return fail(fmt::format("the image the board kept, {}, is newer than the running {} (as a reverted update leaves it): --force rolls forward to it",
                              slot_text(s.secondary), slot_text(s.primary)));
    goal_ = s.secondary;
    stage_ = Stage::rollback;
    return;
  }
  const bool is_new = s.primary && goal_ && *s.primary == *goal_;
  const std::string goal = slot_text(goal_);
  if (stage_ == Stage::check) {
    before_ = running_ = s.primary;
    const std::string running = slot_text(s.primary);
    if (!s.phase) return fail("the board cannot read its boot journal");
    switch (*s.phase) {
      case BootPhase::idle: break;
      case BootPhase::test_pending:
        // staged by a run that was cut: this image's, or another's
        if (s.secondary && *s.secondary == *goal_) return go_reboot(Stage::trial);
        return fail(fmt::format("another image ({}) is staged to test; reboot the board to try it, or ota-push rollback", slot_text(s.secondary)));
      case BootPhase::trial:
        if (is_new) {
          stage_ = Stage::trial;
          boot_deadline_ = now + std::chrono::duration_cast<Clock::duration>(options_.boot_wait);
          return after_status(s, now);
        }
        return fail(fmt::format("{} is on trial; ota-push confirm or rollback it first", running));
      default: return fail(fmt::format("the board's update is {} (a swap under way): reboot it to finish", phase_name(s.phase)));
    }
    if (is_new && !options_.force) return finish(Result::up_to_date, fmt::format("already runs {}", running));
    if (s.primary && *goal_ < *s.primary && !options_.force)
      return fail(fmt::format("the image's {} is older than the running {}: a downgrade (--force allows it)", goal, running));
    stage_ = Stage::push;
    if (!options_.wifi) push_.emplace(image_, options_.chunk_bytes, BusPush::Options{options_.force, options_.no_confirm, options_.resume, 5});
    return;
  }
  running_ = s.primary;
  not_before_ = now + options_.poll_every;
  // a board that answers yet never ends its test (or its revert) is given up at the wait's end,
  // once the answer has shown it did not end
  const auto overdue = [&] {
    return fail(fmt::format("{} within {} s of the reboot (its journal says {}, its self-test {})", stage_ == Stage::revert ? "not reverted" : "no end of the self-test",
                            options_.boot_wait.count(), phase_name(s.phase), rigfw::self_test_state_name(s.self_test)));
  };
  const bool pending = s.phase && (*s.phase == BootPhase::test_pending || *s.phase == BootPhase::swapping || *s.phase == BootPhase::testing);
  if (stage_ == Stage::revert) {
    if (s.phase == BootPhase::idle) return fail(fmt::format("{}; reverted to {}", failure_, slot_text(s.primary)));
    if (s.phase == BootPhase::trial && reboots_ < max_reboots) return go_reboot(Stage::revert);
    if (now >= boot_deadline_) return overdue();
    return;
  }
  // the trial: what the new boot says
  if (pending) {
    // still the old boot (the reboot's answer was the old board's, or it was lost): ask again
    if (reboots_ < max_reboots) return go_reboot(Stage::trial);
    return fail(fmt::format("the board did not restart into its update (its journal says {})", phase_name(s.phase)));
  }
  if (s.phase == BootPhase::trial && is_new) {
    switch (s.self_test) {
      case SelfTestState::running: return now >= boot_deadline_ ? overdue() : void();
      case SelfTestState::awaiting_confirm:
        return finish(Result::on_trial, fmt::format("{} on trial, its self-test passed; ota-push confirm keeps it", goal));
      case SelfTestState::failed:
        failure_ = fmt::format("{} failed its self-test: {}", goal, rigfw::self_test_failure_name(s.failure));
        return go_reboot(Stage::revert);
      case SelfTestState::passed: // the confirm is written; idle at the next status
      case SelfTestState::not_on_trial: return now >= boot_deadline_ ? overdue() : void();
    }
  }
  if (s.phase == BootPhase::idle && is_new && s.self_test == SelfTestState::passed)
    return finish(Result::updated, fmt::format("{} -> {}, self-test passed", slot_text(before_), goal));
  if (s.phase == BootPhase::idle && is_new) return finish(Result::updated, fmt::format("{} -> {}", slot_text(before_), goal));
  if (s.phase == BootPhase::idle)
    return fail(fmt::format("the board booted {}: its bootloader refused the new image and kept the old", slot_text(s.primary)));
  if (now >= boot_deadline_) overdue();
}

void BoardUpdate::refused(rigfw::Fault fault, std::uint8_t detail) {
  if (fault == rigfw::Fault::refused_in_state)
    return fail(fmt::format("the board is {}: it takes an update only when stopped (bus-send estop first)",
                            rigfw::state_name(static_cast<rigfw::BoardState>(detail))));
  if (stage_ == Stage::push && options_.wifi && fault == rigfw::Fault::not_supported) return fail("the board has no WiFi to fetch with: --via bus");
  if (stage_ == Stage::push && push_) {
    push_->refused(fault);
    return fail(push_->error());
  }
  fail(fmt::format("the board refused {}: {}", stage_ == Stage::reboot ? "the reboot" : stage_ == Stage::rollback ? "the rollback" : "ota_status",
                   rigfw::fault_name(fault)));
}

void BoardUpdate::lost(Clock::time_point now) {
  switch (stage_) {
    case Stage::check:
    case Stage::rollback:
      if (++unanswered_ >= status_attempts) fail(stage_ == Stage::check ? "no answer to ota_status" : "no answer to ota_rollback");
      return;
    case Stage::push:
      if (!push_) {
        // ota_fetch unanswered: asked again (a repeat is answered with where things are)
        if (++unanswered_ >= status_attempts) fail("no answer to ota_fetch");
        return;
      }
      push_->lost();
      if (push_->failed()) fail(push_->error());
      return;
    case Stage::fetch:
      not_before_ = now + options_.poll_every;
      if (++unanswered_ >= status_attempts)
        fail("no answer to ota_fetch_status; the board may go on fetching and stage the image (ota-push status shows it)");
      return;
    case Stage::reboot:
      // lost on the way, or the board restarted before its answer got out: its status says which
      stage_ = after_reboot_;
      boot_deadline_ = now + std::chrono::duration_cast<Clock::duration>(options_.boot_wait);
      not_before_ = now + options_.poll_every;
      return;
    case Stage::trial:
    case Stage::revert:
      // away while its bootloader swaps: asked again until the wait is over
      not_before_ = now + options_.poll_every;
      if (now >= boot_deadline_)
        fail(fmt::format("no answer within {} s of the reboot{}", options_.boot_wait.count(), stage_ == Stage::revert ? " (reverting)" : ""));
      return;
    case Stage::done:
    case Stage::failed: return;
  }
}

} // namespace rig::ota
