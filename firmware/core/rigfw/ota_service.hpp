#pragma once
// A board's over-the-air update messages (rigfw/message_ids.hpp, group ota) answered from its
// transfer (rigfw/ota_transfer.hpp: every reply names the next offset the board wants), for the
// board's LinkHandler to call with what the link admits. Every request is answered with
// ota_progress: the stager's status, the next offset, and why finish refused an image.
//   ota_start N     staging of an image of N bytes begins at offset 0 (a repeat: where it is)
//   ota_chunk       offset:u32 and the bytes: written when the offset is the next one; bytes the
//                   board has are acknowledged; past the next offset refused (wrong_offset)
//   ota_query       where the transfer is (after a cut link, the host goes on from there)
//   ota_finish F    the image checked (size, board, SHA-256, signature when keys are configured,
//                   no downgrade unless F bit 0) and marked to test at the next boot; F bit 1:
//                   the host confirms it (the self-test's pass waits on trial for ota_confirm)
//   ota_confirm     the image on trial confirmed, once its self-test has passed (not_tested
//                   before, not_on_trial with none);  ota_rollback: the image the secondary slot
//                   kept back at the next boot
//   ota_reboot      acknowledged, then the board restarts: its bootloader carries the update on
//   ota_fetch       staging begins, and the board fetches the image itself over WiFi by HTTP
//                   ranges (rigfw/ota_fetch.hpp; not_supported on a board without);
//                   ota_fetch_status: where that fetch is (ota_fetch_state)
//   ota_status      ota_slots: the update's phase (on trial, reverting, ...), both slots'
//                   versions, read from the flash, and this boot's self-test (what ota-push
//                   status lists)
// A repeat is not done again: of start, answered with where the transfer is; of finish, confirm,
// rollback or fetch, with what the first one was answered; of reboot, with its ACK; a repeated chunk is harmless (the board already has its bytes). Whether the board may
// update now (it stalls the CPU for every flash row) is the board's to decide before it calls.
#include <stddef.h>
#include <stdint.h>

#include "rigfw/frame.hpp"
#include "rigfw/link_endpoint.hpp"
#include "rigfw/boot_journal.hpp"
#include "rigfw/ota_fetch.hpp"
#include "rigfw/ota_slot_check.hpp"
#include "rigfw/ota_transfer.hpp"
#include "righal/image_verifier.hpp"

namespace rigfw {

inline constexpr size_t ota_progress_bytes = 6;
inline constexpr size_t ota_slots_bytes = 17;

//! True for the ids answer_ota() takes.
constexpr bool is_ota_message(MessageId id) {
  return id == MessageId::ota_start || id == MessageId::ota_chunk || id == MessageId::ota_query || id == MessageId::ota_finish ||
         id == MessageId::ota_confirm || id == MessageId::ota_rollback || id == MessageId::ota_status || id == MessageId::ota_reboot ||
         id == MessageId::ota_fetch || id == MessageId::ota_fetch_status;
}

//! True for the ota requests that only read (always answered, whatever the board's state).
constexpr bool is_ota_reading(MessageId id) {
  return id == MessageId::ota_query || id == MessageId::ota_status || id == MessageId::ota_fetch_status;
}

//! ota_slots: the update's phase and both slots' versions, from the flash, then `test`'s state
//! and failure.
inline size_t put_ota_slots(uint8_t* out, righal::Flash& flash, const OtaLayout& layout, const OtaSelfTest& test) {
  BootState s;
  out[0] = read_boot_state(flash, layout, s) == righal::FlashResult::ok ? static_cast<uint8_t>(s.phase) : 0xFFu;
  const uint32_t slots[2] = {layout.primary, layout.secondary};
  for (int k = 0; k < 2; ++k) {
    OtaVersion v;
    uint8_t* p = out + 1 + 7 * k;
    p[0] = slot_version(flash, slots[k], v) ? 1 : 0;
    detail::put_u16(p + 1, p[0] != 0 ? v.major : 0);
    detail::put_u16(p + 3, p[0] != 0 ? v.minor : 0);
    detail::put_u16(p + 5, p[0] != 0 ? v.patch : 0);
  }
  out[15] = static_cast<uint8_t>(test.state());
  out[16] = static_cast<uint8_t>(test.failure());
  return ota_slots_bytes;
}

inline size_t put_ota_progress(uint8_t* out, const OtaTransferReply& r) {
  out[0] = static_cast<uint8_t>(r.status);
  detail::put_u32(out + 1, r.next_offset);
  out[5] = static_cast<uint8_t>(r.check);
  return ota_progress_bytes;
}

//! The host's ota_confirm: only of an image on trial whose self-test has passed (awaiting the
//! host's word, or passed and confirming itself); else not_on_trial or not_tested.
inline OtaStageStatus host_confirm(OtaTransfer& ota, righal::Flash& flash) {
  BootState s;
  if (read_boot_state(flash, ota.stager().layout(), s) != righal::FlashResult::ok) return OtaStageStatus::flash_error;
  if (s.phase != BootPhase::trial) return OtaStageStatus::not_on_trial;
  const SelfTestState t = ota.self_test().state();
  if (t != SelfTestState::awaiting_confirm && t != SelfTestState::passed) return OtaStageStatus::not_tested;
  const OtaStageStatus r = ota.stager().confirm(flash);
  if (r == OtaStageStatus::ok) ota.self_test().confirmed_by_host();
  return r;
}

//! The OTA request `id` for a board of type `board` with its transfer, flash and verifier.
inline LinkAnswer answer_ota(OtaTransfer& ota, righal::Flash& flash, OtaBoard board, righal::ImageVerifier& verifier, MessageId id,
                             const uint8_t* payload, uint8_t len, bool repeat, uint8_t* reply) {
  if (id == MessageId::ota_status)
    return link_data(MessageId::ota_slots, static_cast<uint8_t>(put_ota_slots(reply, flash, ota.stager().layout(), ota.self_test())));
  if (id == MessageId::ota_reboot) {
    if (!repeat) ota.request_reboot();
    return LinkAnswer{};
  }
  if (id == MessageId::ota_fetch_status) {
    OtaFetchReport none;
    return link_data(MessageId::ota_fetch_state, static_cast<uint8_t>(put_fetch_report(reply, ota.fetch() != nullptr ? ota.fetch()->report() : none)));
  }
  if (id == MessageId::ota_fetch) {
    OtaFetchRequest f;
    if (ota.fetch() == nullptr) return link_refusal(Fault::not_supported, 0); // a board without WiFi
    if (!get_fetch_request(payload, len, f)) return link_refusal(Fault::bad_payload, 0);
    OtaTransferReply r = ota.query();
    if (repeat && ota.answered_last(static_cast<uint8_t>(id))) {
      r = ota.last_reply();
    } else if (!repeat) {
      r.status = ota.fetch()->start(f, ota, flash);
      r.next_offset = ota.stager().next_offset();
      ota.remember(static_cast<uint8_t>(id), r);
    }
    return link_data(MessageId::ota_progress, static_cast<uint8_t>(put_ota_progress(reply, r)));
  }
  OtaTransferReply r = ota.query();
  const bool remembered = id == MessageId::ota_finish || id == MessageId::ota_confirm || id == MessageId::ota_rollback;
  if (repeat && remembered && ota.answered_last(static_cast<uint8_t>(id))) {
    r = ota.last_reply();
  } else if (!repeat || id == MessageId::ota_chunk) {
    switch (id) {
      case MessageId::ota_start: r = ota.start(flash, detail::get_u32(payload)); break;
      case MessageId::ota_chunk:
        r = ota.chunk(flash, detail::get_u32(payload), payload + 4, static_cast<uint32_t>(len - 4));
        break;
      case MessageId::ota_finish:
        r = ota.finish(flash, board, verifier, (payload[0] & ota_finish_force) != 0, (payload[0] & ota_finish_host_confirms) != 0);
        break;
      case MessageId::ota_confirm: r.status = host_confirm(ota, flash); break;
      case MessageId::ota_rollback: r.status = ota.stager().request_rollback(flash, board, verifier, r.check); break;
      default: break;
    }
    if (remembered) ota.remember(static_cast<uint8_t>(id), r);
  }
  return link_data(MessageId::ota_progress, static_cast<uint8_t>(put_ota_progress(reply, r)));
}

} // namespace rigfw
