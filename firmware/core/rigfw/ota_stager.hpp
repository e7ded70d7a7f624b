#pragma once
// The app's side of an update (doc/design.md, OTA): it receives an image in pieces, in order,
// into the secondary slot, checks it (rigfw/ota_slot_check.hpp, and that it is no older than the
// confirmed image unless forced) and only then marks it to test in the boot journal. It also
// confirms an image on trial after the app's self-test, and asks for an explicit rollback to the
// image the secondary slot kept. The transport (bus chunks or HTTP ranges) asks next_offset()
// where to go on, so a cut link resumes from the board's word, never the host's guess.
#include <stdint.h>

#include "righal/flash.hpp"
#include "righal/image_verifier.hpp"
#include "rigfw/boot_journal.hpp"
#include "rigfw/ota_slot_check.hpp"

namespace rigfw {

//! What a staging call found; the numbers are stable (they cross the wire in replies).
enum class OtaStageStatus : uint8_t {
  ok = 0,
  busy = 1,         //!< an update is under way (an image staged, swapping or on trial)
  too_large = 2,    //!< the image does not fit the slot
  wrong_offset = 3, //!< a piece not at next_offset()
  not_started = 4,  //!< no begin(), or the image is complete
  flash_error = 5,
  rejected = 6,     //!< finish() found the image invalid (its OtaCheck says why); nothing marked
  not_on_trial = 7, //!< confirm() with no image on trial
  not_tested = 8,   //!< the host's confirm of an image whose self-test has not passed
  no_server = 9,    //!< a fetch over WiFi reached no server (OtaFetch::max_failed_connects in a row)
};

//! The status's name, for messages ("unknown" for a number not in the list).
constexpr const char* ota_stage_status_name(OtaStageStatus s) {
  switch (s) {
    case OtaStageStatus::ok: return "ok";
    case OtaStageStatus::busy: return "busy";
    case OtaStageStatus::too_large: return "too_large";
    case OtaStageStatus::wrong_offset: return "wrong_offset";
    case OtaStageStatus::not_started: return "not_started";
    case OtaStageStatus::flash_error: return "flash_error";
    case OtaStageStatus::rejected: return "rejected";
    case OtaStageStatus::not_on_trial: return "not_on_trial";
    case OtaStageStatus::not_tested: return "not_tested";
    case OtaStageStatus::no_server: return "no_server";
  }
  return "unknown";
}

class OtaStager {
 public:
  explicit OtaStager(const OtaLayout& layout) : layout_(layout) {}

  //! Starts receiving an image of `image_bytes` (header and payload); the journal is cleared.
  OtaStageStatus begin(righal::Flash& flash, uint32_t image_bytes) {
    receiving_ = false;
    BootState s;
    if (read_boot_state(flash, layout_, s) != righal::FlashResult::ok) return OtaStageStatus::flash_error;
    if (s.phase != BootPhase::idle) return OtaStageStatus::busy;
    if (image_bytes > layout_.slot_bytes || image_bytes < ota_header_bytes) return OtaStageStatus::too_large;
    if (erase_boot_journal(flash, layout_, s) != righal::FlashResult::ok) return OtaStageStatus::flash_error;
    image_bytes_ = image_bytes;
    next_offset_ = 0;
    buffered_ = 0;
    flushed_ = 0;
    receiving_ = true;
    return OtaStageStatus::ok;
  }

  //! Takes `n` bytes at `offset` (which must be next_offset()).
  OtaStageStatus write(righal::Flash& flash, uint32_t offset, const uint8_t* data, uint32_t n) {
    if (!receiving_) return OtaStageStatus::not_started;
    if (offset != next_offset_) return OtaStageStatus::wrong_offset;
    if (n > image_bytes_ - next_offset_) return OtaStageStatus::too_large;
    for (uint32_t i = 0; i < n; ++i) {
      page_[buffered_++] = data[i];
      if (buffered_ == page_bytes() && flush_page(flash) != righal::FlashResult::ok) {
        receiving_ = false;
        return OtaStageStatus::flash_error;
      }
    }
    next_offset_ += n;
    return OtaStageStatus::ok;
  }

  //! The offset of the next byte the board wants (0 before begin()).
  [[nodiscard]] uint32_t next_offset() const { return next_offset_; }
  [[nodiscard]] bool receiving() const { return receiving_; }
  //! The size of the image being received (begin()'s).
  [[nodiscard]] uint32_t image_bytes() const { return image_bytes_; }
  [[nodiscard]] const OtaLayout& layout() const { return layout_; }

  //! Writes the last page, checks the image and marks it to test. `check` says why an image was
  //! refused (status rejected); `force` accepts an image older than the confirmed one;
  //! `host_confirms` leaves it on trial after its self-test until the host confirms it.
  OtaStageStatus finish(righal::Flash& flash, OtaBoard board, righal::ImageVerifier& verifier, bool force, OtaCheck& check,
                        bool host_confirms = false) {
    check = OtaCheck::ok;
    if (!receiving_) return OtaStageStatus::not_started;
    if (next_offset_ != image_bytes_) {
      check = OtaCheck::size_mismatch;
      return OtaStageStatus::rejected;
    }
    if (buffered_ > 0) {
      for (uint32_t k = buffered_; k < page_bytes(); ++k) page_[k] = 0xFF;
      buffered_ = page_bytes();
      const righal::FlashResult r = flush_page(flash);
      receiving_ = false;
      if (r != righal::FlashResult::ok) return OtaStageStatus::flash_error;
    }
    receiving_ = false;
    OtaHeader h;
    check = check_slot(flash, layout_.secondary, layout_.slot_bytes, board, verifier, h);
    if (check == OtaCheck::ok && ota_header_bytes + h.payload_bytes != image_bytes_) check = OtaCheck::size_mismatch;
    OtaVersion running;
    if (check == OtaCheck::ok && !force && slot_version(flash, layout_.primary, running) && h.version < running)
      check = OtaCheck::downgrade;
    if (check == OtaCheck::flash_error) return OtaStageStatus::flash_error;
    if (check != OtaCheck::ok) return OtaStageStatus::rejected;
    return mark_to_test(flash, host_confirms);
  }

  //! Confirms the image on trial (after the app's self-test passed); ok also when already confirmed.
  OtaStageStatus confirm(righal::Flash& flash) {
    BootState s;
    if (read_boot_state(flash, layout_, s) != righal::FlashResult::ok) return OtaStageStatus::flash_error;
    if (s.phase == BootPhase::idle) return OtaStageStatus::ok;
    if (s.phase != BootPhase::trial) return OtaStageStatus::not_on_trial;
    return append_boot_entry(flash, layout_, s, BootEntry::confirmed) == righal::FlashResult::ok ? OtaStageStatus::ok
                                                                                                 : OtaStageStatus::flash_error;
  }

  //! Marks the image the secondary slot kept (the one before the last update) to test, whatever
  //! its version: the explicit rollback.
  OtaStageStatus request_rollback(righal::Flash& flash, OtaBoard board, righal::ImageVerifier& verifier, OtaCheck& check) {
    receiving_ = false;
    BootState s;
    if (read_boot_state(flash, layout_, s) != righal::FlashResult::ok) return OtaStageStatus::flash_error;
    if (s.phase != BootPhase::idle) return OtaStageStatus::busy;
    OtaHeader h;
    check = check_slot(flash, layout_.secondary, layout_.slot_bytes, board, verifier, h);
    if (check == OtaCheck::flash_error) return OtaStageStatus::flash_error;
    if (check != OtaCheck::ok) return OtaStageStatus::rejected;
    if (erase_boot_journal(flash, layout_, s) != righal::FlashResult::ok) return OtaStageStatus::flash_error;
    return mark_to_test(flash, false);
  }

 private:
  static constexpr uint32_t page_capacity = 64;
  [[nodiscard]] uint32_t page_bytes() const { return layout_.page_bytes < page_capacity ? layout_.page_bytes : page_capacity; }

  OtaStageStatus mark_to_test(righal::Flash& flash, bool host_confirms) {
    BootState s;
    if (read_boot_state(flash, layout_, s) != righal::FlashResult::ok ||
        append_boot_entry(flash, layout_, s, BootEntry::test_requested, host_confirms ? 1 : 0) != righal::FlashResult::ok)
      return OtaStageStatus::flash_error;
    return OtaStageStatus::ok;
  }

  // the buffered page to the secondary slot, its row erased first when the page opens one
  righal::FlashResult flush_page(righal::Flash& flash) {
    const uint32_t at = layout_.secondary + flushed_;
    if (flushed_ % layout_.row_bytes == 0) {
      const righal::FlashResult r = flash.erase(at);
      if (r != righal::FlashResult::ok) return r;
    }
    const righal::FlashResult r = flash.write(at, page_, page_bytes());
    if (r == righal::FlashResult::ok) {
      buffered_ = 0;
      flushed_ += page_bytes();
    }
    return r;
  }

  OtaLayout layout_;
  uint32_t image_bytes_ = 0;
  uint32_t next_offset_ = 0;
  uint32_t buffered_ = 0; //!< bytes in page_, not yet in flash
  uint32_t flushed_ = 0;  //!< bytes of the image in flash
  bool receiving_ = false;
  uint8_t page_[page_capacity] = {};
};

} // namespace rigfw
