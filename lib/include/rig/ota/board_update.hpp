#pragma once
// One board's whole update over the bus, as a state machine whoever carries the frames drives
// (ota-push through rig/bus/link_group.hpp; the tests in emulated time), MCUboot's way:
//   check     ota_status: what runs, and whether an update is already under way (a resumed
//             run goes on from where the board is)
//   push      the image in chunks at the board's offset (rig/ota/bus_push.hpp), then finish:
//             the board checks it and marks it to test
//   reboot    ota_reboot: the bootloader swaps it in and boots it on trial
//   trial     ota_status until the self-test has ended: passed and confirmed (or left on trial
//             for `ota-push confirm` with no_confirm); failed: rebooted once more, which reverts
// A rollback (ota-push rollback) is the same with ota_rollback for the push: the image the
// secondary slot kept goes on trial at the reboot. Over WiFi the push is ota_fetch (the board
// fetches the image from ota-push's server, rigfw/ota_fetch.hpp) and ota_fetch_status until the
// fetch has finished.
// It asks ota_status while the board is away (its swap stalls it for seconds) until `boot_wait`
// has passed. Each request is one next(), then answered(), refused() or lost().
#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rig/bus/link_client.hpp"
#include "rig/ota/board_slots.hpp"
#include "rig/ota/bus_push.hpp"
#include "rigfw/ota_fetch.hpp"
#include "rigfw/ota_image.hpp"

namespace rig::ota {

//! Where a board fetches its image over WiFi: the server's address as the board reaches it.
struct FetchFrom {
  std::array<std::uint8_t, 4> ip{127, 0, 0, 1};
  std::uint16_t port = 0;
  std::string path; //!< "/joint-1.4.0.rigimg"
};

struct UpdateOptions {
  bool force = false;        //!< a downgrade (or the same version again) allowed
  bool no_confirm = false;   //!< the new image left on trial after its self-test, for ota-push confirm
                             //!< (force: also a rollback to a kept image newer than the running one)
  bool resume = false;       //!< a transfer under way on the board goes on from its offset
  std::uint32_t chunk_bytes = 232;
  std::chrono::milliseconds poll_every{100}; //!< between status requests while the board boots
  std::chrono::duration<double> boot_wait{60}; //!< for the board to come back after a reboot
  std::optional<FetchFrom> wifi; //!< the board fetches the image itself (none: the push in chunks)
};

class BoardUpdate {
 public:
  using Clock = std::chrono::steady_clock;
  enum class Stage { check, push, fetch, rollback, reboot, trial, revert, done, failed };
  //! How it ended.
  enum class Result { none, updated, on_trial, up_to_date, failed };

  //! The update of one board to `image` (a packed, checked .rigimg whose header is `header`).
  BoardUpdate(std::span<const std::uint8_t> image, const rigfw::OtaHeader& header, UpdateOptions options);
  //! The rollback of one board to the image its secondary slot kept.
  explicit BoardUpdate(UpdateOptions options);

  //! The request to send at `now`, or none yet (a status poll's pause): ask again later.
  std::optional<BusPush::Request> next(Clock::time_point now);
  void answered(const bus::LinkReply& reply, Clock::time_point now);
  void refused(rigfw::Fault fault, std::uint8_t detail);
  void lost(Clock::time_point now);

  [[nodiscard]] Stage stage() const { return stage_; }
  [[nodiscard]] bool ended() const { return stage_ == Stage::done || stage_ == Stage::failed; }
  [[nodiscard]] Result result() const { return result_; }
  //! What happened, for the summary ("updated 1.0.0 -> 1.4.0", "the board refused the image: downgrade").
  [[nodiscard]] const std::string& message() const { return message_; }
  [[nodiscard]] std::optional<rigfw::OtaVersion> before() const { return before_; }
  [[nodiscard]] std::optional<rigfw::OtaVersion> running() const { return running_; }
  //! The version it goes to (a rollback's once the board has said what it kept).
  [[nodiscard]] std::optional<rigfw::OtaVersion> goal() const { return goal_; }
  //! Image bytes sent in chunks, resent ones included; the board's offset; the image's size.
  [[nodiscard]] std::uint64_t bytes_sent() const { return push_ ? push_->bytes_sent() : fetched_.body_bytes; }
  [[nodiscard]] std::uint32_t offset() const { return push_ ? push_->board_offset() : fetched_.next_offset; }
  //! Over WiFi: the connections the board lost mid-response and made again.
  [[nodiscard]] std::uint32_t cuts() const { return fetched_.cuts; }
  [[nodiscard]] std::uint32_t image_bytes() const { return static_cast<std::uint32_t>(image_.size()); }
  [[nodiscard]] static const char* stage_name(Stage s);

 private:
  void after_status(const BoardSlots& s, Clock::time_point now);
  void fail(std::string why);
  void finish(Result r, std::string what);
  void go_reboot(Stage then);

  std::vector<std::uint8_t> image_;   // empty: a rollback
  std::optional<rigfw::OtaVersion> goal_; // the version the board should end up running
  UpdateOptions options_;
  Stage stage_ = Stage::check;
  Stage after_reboot_ = Stage::trial; // trial, or revert (a failed self-test reverting)
  Result result_ = Result::none;
  std::optional<BusPush> push_;
  rigfw::OtaFetchReport fetched_; // over WiFi: the board's last word on its fetch
  std::uint32_t progress_offset_ = 0;             // over WiFi: the offset last seen to move
  std::optional<Clock::time_point> progress_at_;  // and when
  std::optional<rigfw::OtaVersion> before_, running_;
  std::optional<Clock::time_point> not_before_; // the next status poll
  Clock::time_point boot_deadline_;
  int unanswered_ = 0;
  int reboots_ = 0;
  std::string failure_; // a failed self-test's reason, for the revert's message
  std::string message_;
};

} // namespace rig::ota
