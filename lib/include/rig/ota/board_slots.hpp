#pragma once
// What a board says of its update (ota_status -> ota_slots, rigfw/ota_service.hpp): the phase
// of its boot journal, both slots' versions and this boot's self-test, as ota-push status lists.
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "rigfw/boot_journal.hpp"
#include "rigfw/ota_image.hpp"
#include "rigfw/ota_self_test.hpp"

namespace rig::ota {

struct BoardSlots {
  std::optional<rigfw::BootPhase> phase;          //!< none: the journal could not be read
  std::optional<rigfw::OtaVersion> primary;       //!< the image that runs (none: no valid header)
  std::optional<rigfw::OtaVersion> secondary;     //!< the staged image, or the one kept after an update
  rigfw::SelfTestState self_test = rigfw::SelfTestState::not_on_trial;
  rigfw::SelfTestFailure failure = rigfw::SelfTestFailure::none;
};

//! ota_slots' payload; false when it is not 17 bytes.
bool read_slots(std::span<const std::uint8_t> payload, BoardSlots& s);

//! The phase's name as ota-push prints it ("idle", "test_pending", ..., "unreadable").
std::string phase_name(const std::optional<rigfw::BootPhase>& phase);
//! A slot's version as text, "-" for none.
std::string slot_text(const std::optional<rigfw::OtaVersion>& v);

} // namespace rig::ota
