#pragma once
// The boot journal (doc/design.md, OTA): an append-only log in its own flash area that holds the
// update's state and the swap's progress, so that a reset at any moment resumes where the flash
// says the update was. Each entry is one 32-bit word written once into erased flash:
//   byte 0 kind (BootEntry) | bytes 1-2 argument, little-endian | byte 3 check = 0x5A ^ the others
// A word of 0xFF ends the log; a word whose check fails (a write torn by a power cut), or an entry
// that does not follow from the state before it, is skipped.
// The state is the log read in order (MCUboot's test/confirm/revert model):
//   idle --test_requested--> test_pending --swap_begin--> swapping --step_done x 3n--> swap_done:
//   testing --trial_boot--> trial --confirmed--> idle
//                                 \--(a boot before confirmed) revert_begin--> reverting --> idle
// An update erases the log only when it is idle, so an erased log means idle too.
#include <stdint.h>

#include "righal/flash.hpp"
#include "rigfw/ota_flash_layout.hpp"

namespace rigfw {

//! The kinds of journal entry; the numbers are stable (they are in the flash of every board).
enum class BootEntry : uint8_t {
  test_requested = 1, //!< a verified image waits in the secondary slot (argument bit 0: the host confirms it)
  swap_begin = 2,     //!< the bootloader swaps the slots for a test (argument: sectors)
  step_done = 3,      //!< swap step `argument` is complete (three steps a sector)
  swap_done = 4,      //!< the new image is in the primary slot, not yet booted
  trial_boot = 5,     //!< the new image was booted once; it must confirm itself
  confirmed = 6,      //!< the image on trial passed its self-test and stays
  revert_begin = 7,   //!< the bootloader swaps the slots back (argument: sectors)
  revert_done = 8,    //!< the old image is back in the primary slot
  test_rejected = 9,  //!< the bootloader found the staged image invalid and dropped it
};

//! Where the update is, as the journal tells it; the numbers are stable (reported on the wire).
enum class BootPhase : uint8_t {
  idle = 0,         //!< the primary slot's image is confirmed
  test_pending = 1, //!< an image is staged and verified; the next boot swaps it in
  swapping = 2,     //!< the swap for a test is under way
  testing = 3,      //!< swapped in, about to be booted for its trial
  trial = 4,        //!< booted; confirms itself, or the next boot reverts it
  reverting = 5,    //!< the swap back is under way
};

struct BootState {
  BootPhase phase = BootPhase::idle;
  uint16_t sectors = 0;    //!< sectors the current swap moves
  uint16_t steps_done = 0; //!< swap steps complete
  uint32_t next_entry = 0; //!< offset (from the journal's start) of the first free word
  bool host_confirms = false; //!< the image to test waits for the host's confirm after its self-test
};

namespace detail {
constexpr uint8_t journal_check(uint8_t kind, uint16_t arg) {
  return static_cast<uint8_t>(0x5Au ^ kind ^ (arg & 0xFFu) ^ (arg >> 8));
}
// the state after one more entry; an entry that does not follow from the state (a torn write
// whose check byte happens to match) changes nothing
constexpr void apply_boot_entry(BootState& s, BootEntry kind, uint16_t arg, uint16_t max_sectors) {
  const bool swap_running = s.phase == BootPhase::swapping || s.phase == BootPhase::reverting;
  const bool swap_complete = swap_running && s.steps_done == 3u * s.sectors;
  switch (kind) {
    case BootEntry::test_requested:
      if (s.phase == BootPhase::idle) {
        s.phase = BootPhase::test_pending;
        s.host_confirms = (arg & 1u) != 0;
      }
      break;
    case BootEntry::swap_begin:
    case BootEntry::revert_begin:
      if (arg == 0 || arg > max_sectors) break;
      if (kind == BootEntry::swap_begin ? s.phase != BootPhase::test_pending : s.phase != BootPhase::trial) break;
      s.phase = kind == BootEntry::swap_begin ? BootPhase::swapping : BootPhase::reverting;
      s.sectors = arg;
      s.steps_done = 0;
      break;
    case BootEntry::step_done:
      if (swap_running && arg == s.steps_done && arg < 3u * s.sectors) s.steps_done = static_cast<uint16_t>(arg + 1u);
      break;
    case BootEntry::swap_done:
      if (swap_complete && s.phase == BootPhase::swapping) s.phase = BootPhase::testing;
      break;
    case BootEntry::revert_done:
      if (swap_complete && s.phase == BootPhase::reverting) s.phase = BootPhase::idle;
      break;
    case BootEntry::trial_boot:
      if (s.phase == BootPhase::testing) s.phase = BootPhase::trial;
      break;
    case BootEntry::confirmed:
      if (s.phase == BootPhase::trial) s.phase = BootPhase::idle;
      break;
    case BootEntry::test_rejected:
      if (s.phase == BootPhase::test_pending) s.phase = BootPhase::idle;
      break;
  }
}
} // namespace detail

//! Reads the journal into `s`.
inline righal::FlashResult read_boot_state(righal::Flash& flash, const OtaLayout& layout, BootState& s) {
  s = BootState{};
  for (uint32_t at = 0; at < layout.journal_bytes; at += 4) {
    uint8_t w[4];
    const righal::FlashResult r = flash.read(layout.journal + at, w, 4);
    if (r != righal::FlashResult::ok) return r;
    s.next_entry = at + 4;
    if (w[0] == 0xFF && w[1] == 0xFF && w[2] == 0xFF && w[3] == 0xFF) {
      s.next_entry = at;
      return righal::FlashResult::ok;
    }
    const uint16_t arg = static_cast<uint16_t>(w[1] | (w[2] << 8));
    const bool known = w[0] >= uint8_t(BootEntry::test_requested) && w[0] <= uint8_t(BootEntry::test_rejected);
    if (known && w[3] == detail::journal_check(w[0], arg))
      detail::apply_boot_entry(s, BootEntry(w[0]), arg, static_cast<uint16_t>(layout.sectors_per_slot()));
  }
  return righal::FlashResult::ok;
}

//! Appends an entry and applies it to `s` (which must be the journal's state); out_of_range when full.
inline righal::FlashResult append_boot_entry(righal::Flash& flash, const OtaLayout& layout, BootState& s, BootEntry kind,
                                             uint16_t arg = 0) {
  if (s.next_entry + 4 > layout.journal_bytes) return righal::FlashResult::out_of_range;
  const uint8_t k = static_cast<uint8_t>(kind);
  const uint8_t w[4] = {k, static_cast<uint8_t>(arg & 0xFFu), static_cast<uint8_t>(arg >> 8), detail::journal_check(k, arg)};
  const righal::FlashResult r = flash.write(layout.journal + s.next_entry, w, 4);
  if (r != righal::FlashResult::ok) return r;
  s.next_entry += 4;
  detail::apply_boot_entry(s, kind, arg, static_cast<uint16_t>(layout.sectors_per_slot()));
  return righal::FlashResult::ok;
}

//! Erases the journal, first row first (a cut part-way leaves an empty first row: idle). Rows
//! already blank are left alone: each erase stalls the CPU 6 ms, and an update's log fills one
//! row of the eight.
inline righal::FlashResult erase_boot_journal(righal::Flash& flash, const OtaLayout& layout, BootState& s) {
  for (uint32_t at = 0; at < layout.journal_bytes; at += layout.row_bytes) {
    bool blank = true;
    for (uint32_t k = 0; k < layout.row_bytes && blank; k += 4) {
      uint8_t w[4];
      const righal::FlashResult r = flash.read(layout.journal + at + k, w, 4);
      if (r != righal::FlashResult::ok) return r;
      blank = w[0] == 0xFF && w[1] == 0xFF && w[2] == 0xFF && w[3] == 0xFF;
    }
    if (blank) continue;
    const righal::FlashResult r = flash.erase(layout.journal + at);
    if (r != righal::FlashResult::ok) return r;
  }
  s = BootState{};
  return righal::FlashResult::ok;
}

} // namespace rigfw
