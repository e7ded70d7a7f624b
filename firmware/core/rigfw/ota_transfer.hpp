#pragma once
// The board's side of a chunked image transfer (doc/design.md, OTA), whatever carries it (bus
// frames through the main board, or HTTP ranges over WiFi): every reply names the next offset the
// board wants, so the host never guesses. A chunk the board already has (resent after a lost
// reply) is acknowledged without writing; a chunk past a gap is refused with the offset wanted;
// after a cut link the host asks (query) and goes on from the board's offset.
#include <stdint.h>

#include "rigfw/ota_self_test.hpp"
#include "rigfw/ota_stager.hpp"

namespace rigfw {

inline constexpr uint8_t ota_finish_force = 0x01;         //!< ota_finish's flags: a downgrade allowed
inline constexpr uint8_t ota_finish_host_confirms = 0x02; //!< the host confirms after the self-test
inline constexpr uint8_t ota_fetch_resume = 0x04;         //!< ota_fetch: go on with a transfer of this size under way

class OtaFetch; // rigfw/ota_fetch.hpp: the same transfer fetched over WiFi

//! What the board answers to every transfer request.
struct OtaTransferReply {
  OtaStageStatus status = OtaStageStatus::ok;
  uint32_t next_offset = 0;        //!< the first byte the board does not have yet
  OtaCheck check = OtaCheck::ok;   //!< why finish refused the image
};

class OtaTransfer {
 public:
  explicit OtaTransfer(const OtaLayout& layout) : stager_(layout) {}

  //! A new image of `image_bytes`: staging starts from offset 0.
  OtaTransferReply start(righal::Flash& flash, uint32_t image_bytes) { return reply(stager_.begin(flash, image_bytes)); }

  //! `n` bytes at `offset`: written when it is the next offset; a repeat of bytes the board has
  //! is acknowledged; past the next offset, refused (wrong_offset) with the offset wanted.
  OtaTransferReply chunk(righal::Flash& flash, uint32_t offset, const uint8_t* data, uint32_t n) {
    if (!stager_.receiving()) return reply(OtaStageStatus::not_started);
    const uint32_t next = stager_.next_offset();
    if (offset > next) return reply(OtaStageStatus::wrong_offset);
    if (offset + n <= next) return reply(OtaStageStatus::ok);
    // the part of the chunk the board does not have yet
    const uint32_t skip = next - offset;
    return reply(stager_.write(flash, next, data + skip, n - skip));
  }

  //! Where the transfer is (after a cut link).
  [[nodiscard]] OtaTransferReply query() const { return reply(stager_.receiving() ? OtaStageStatus::ok : OtaStageStatus::not_started); }

  //! The last chunk is in: check the image and mark it to test (`host_confirms`: see OtaStager).
  OtaTransferReply finish(righal::Flash& flash, OtaBoard board, righal::ImageVerifier& verifier, bool force, bool host_confirms = false) {
    OtaTransferReply r;
    r.next_offset = stager_.next_offset();
    r.status = stager_.finish(flash, board, verifier, force, r.check, host_confirms);
    return r;
  }

  OtaStager& stager() { return stager_; }
  //! This boot's self-test: the board sets it at its start and steps it after each period;
  //! ota_status reports it, ota_confirm ends it.
  OtaSelfTest& self_test() { return self_test_; }
  [[nodiscard]] const OtaSelfTest& self_test() const { return self_test_; }
  //! ota_reboot was answered: the board restarts (its bootloader runs) once the answer is out.
  [[nodiscard]] bool reboot_requested() const { return reboot_requested_; }
  void request_reboot() { reboot_requested_ = true; }
  //! The answer the service gave the last finish, confirm, rollback or fetch, for a repeat of it
  //! (the same request again after its answer was lost): answered as the first time.
  void remember(uint8_t id, const OtaTransferReply& r) {
    last_id_ = id;
    last_reply_ = r;
  }
  [[nodiscard]] bool answered_last(uint8_t id) const { return last_id_ == id; }
  [[nodiscard]] const OtaTransferReply& last_reply() const { return last_reply_; }
  //! The board's fetch over WiFi, when it has one (it polls it in its loop; ota_fetch starts it).
  void attach_fetch(OtaFetch* fetch) { fetch_ = fetch; }
  [[nodiscard]] OtaFetch* fetch() const { return fetch_; }

 private:
  [[nodiscard]] OtaTransferReply reply(OtaStageStatus s) const {
    OtaTransferReply r;
    r.status = s;
    r.next_offset = stager_.next_offset();
    return r;
  }

  OtaStager stager_;
  OtaSelfTest self_test_;
  bool reboot_requested_ = false;
  OtaFetch* fetch_ = nullptr;
  uint8_t last_id_ = 0;
  OtaTransferReply last_reply_;
};

} // namespace rigfw
