// What a board says of its update (rig/ota/board_slots.hpp).
#include "rig/ota/board_slots.hpp"

#include "rig/ota/image_file.hpp"
#include "rigfw/frame.hpp"
#include "rigfw/ota_service.hpp"

namespace rig::ota {

bool read_slots(std::span<const std::uint8_t> payload, BoardSlots& s) {
  if (payload.size() != rigfw::ota_slots_bytes) return false;
  s = BoardSlots{};
  if (payload[0] <= static_cast<std::uint8_t>(rigfw::BootPhase::reverting)) s.phase = static_cast<rigfw::BootPhase>(payload[0]);
  // per slot: valid:u8 major:u16 minor:u16 patch:u16
  const auto version = [&](std::size_t at) -> std::optional<rigfw::OtaVersion> {
    if (payload[at] == 0) return std::nullopt;
    return rigfw::OtaVersion{rigfw::detail::get_u16(payload.data() + at + 1), rigfw::detail::get_u16(payload.data() + at + 3),
                             rigfw::detail::get_u16(payload.data() + at + 5)};
  };
  s.primary = version(1);
  s.secondary = version(8);
  s.self_test = static_cast<rigfw::SelfTestState>(payload[15]);
  s.failure = static_cast<rigfw::SelfTestFailure>(payload[16]);
  return true;
}

std::string phase_name(const std::optional<rigfw::BootPhase>& phase) {
  if (!phase) return "unreadable";
  switch (*phase) {
    case rigfw::BootPhase::idle: return "idle";
    case rigfw::BootPhase::test_pending: return "test_pending";
    case rigfw::BootPhase::swapping: return "swapping";
    case rigfw::BootPhase::testing: return "testing";
    case rigfw::BootPhase::trial: return "trial";
    case rigfw::BootPhase::reverting: return "reverting";
  }
  return "unknown";
}

std::string slot_text(const std::optional<rigfw::OtaVersion>& v) { return v ? version_text(*v) : "-"; }

} // namespace rig::ota
