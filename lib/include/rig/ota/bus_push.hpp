#pragma once
// One board's update pushed in chunks over the bus (doc/design.md, OTA: Over the bus), as a state
// machine that whoever carries the frames drives: ota-push over its transport, the tests in
// emulated time. It says what to send next and takes what came back: every answer names the next
// offset the board wants, so after a lost request or answer the push asks (ota_query) and goes on
// from there, never guessing. start -> chunks at the board's offset -> finish; it fails on a
// refusal, on a status that is not ok, and after `attempts` unanswered requests in a row.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "rigfw/message_ids.hpp"
#include "rigfw/ota_stager.hpp"

namespace rig::ota {

//! What ota_progress says (rigfw/ota_service.hpp).
struct BusProgress {
  rigfw::OtaStageStatus status = rigfw::OtaStageStatus::ok;
  std::uint32_t next_offset = 0;
  rigfw::OtaCheck check = rigfw::OtaCheck::ok;
};

//! ota_progress's payload; false when it is not 6 bytes.
bool read_progress(std::span<const std::uint8_t> payload, BusProgress& p);

class BusPush {
 public:
  struct Request {
    rigfw::MessageId id;
    std::vector<std::uint8_t> payload;
  };

  //! How the push begins and ends beyond its image.
  struct Options {
    bool force = false;         //!< finish allows a downgrade
    bool host_confirms = false; //!< finish leaves the image on trial after its self-test for the host's confirm
    bool resume = false;        //!< ask first: a transfer under way goes on from the board's offset
    int attempts = 5;           //!< unanswered requests in a row before it gives up
  };
  //! The push of `image` (a packed .rigimg) in chunks of at most `chunk_bytes` (<= 236).
  BusPush(std::span<const std::uint8_t> image, std::uint32_t chunk_bytes, Options options);
  //! The same, `force` allowing a downgrade, giving up after `attempts` unanswered requests in a row.
  BusPush(std::span<const std::uint8_t> image, std::uint32_t chunk_bytes, bool force, int attempts = 5)
      : BusPush(image, chunk_bytes, Options{force, false, false, attempts}) {}

  //! The request to send now, once for each request sent (a chunk's bytes count as sent); then
  //! answered(), refused() or lost().
  [[nodiscard]] Request next();
  //! The board's ota_progress to the last request.
  void answered(const BusProgress& p);
  //! The board refused the last request (a NACK: its fault).
  void refused(rigfw::Fault fault);
  //! The last request or its answer was lost (a timeout).
  void lost();

  [[nodiscard]] bool done() const { return phase_ == Phase::done; }
  [[nodiscard]] bool failed() const { return phase_ == Phase::failed; }
  //! Why it failed.
  [[nodiscard]] const std::string& error() const { return error_; }
  //! Image bytes sent in chunks so far, resent ones included.
  [[nodiscard]] std::uint64_t bytes_sent() const { return bytes_sent_; }
  [[nodiscard]] std::uint32_t board_offset() const { return offset_; }
  [[nodiscard]] std::uint32_t image_bytes() const { return static_cast<std::uint32_t>(image_.size()); }

 private:
  enum class Phase { start, chunks, query, finish, done, failed };
  void fail(std::string why);

  std::vector<std::uint8_t> image_;
  std::uint32_t chunk_bytes_;
  Options options_;
  bool resuming_ = false; // the first query of a resumed push: not_started means start afresh
  Phase phase_ = Phase::start;
  Phase resume_ = Phase::start; // what a query resumes
  std::uint32_t offset_ = 0;    // the board's next offset, as it last said
  int unanswered_ = 0;
  std::uint64_t bytes_sent_ = 0;
  std::string error_;
};

} // namespace rig::ota
