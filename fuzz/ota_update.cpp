// The joint board's update state machine fed random messages: the transfer (rigfw/ota_transfer.hpp)
// over the stager (ota_stager.hpp), the app's confirm and rollback, resets through the bootloader
// (boot_loader.hpp, boot_swap.hpp, boot_journal.hpp) and power cuts, on the emulated SAMD21 flash
// with a factory image in the primary slot. The input is a run of messages, one byte saying which:
//   0 start N   1 chunk (at the board's offset or anywhere) of up to 255 bytes   2 query
//   3 finish    4 confirm   5 rollback   6 reset (boot)   7 power cut after K flash operations
//   8 the host's whole upload of a valid image (payload and version from the input)
// Invariants, whatever the messages: every reply names an offset within the image announced; the
// board never writes flash that is not erased; the parameter area never changes; and every boot
// with the power on runs a whole image that checks (confirmed or on trial), never none.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "fuzz_check.hpp"
#include "joint/settings.hpp"
#include "rig/ota/image_file.hpp"
#include "rigfw/boot_loader.hpp"
#include "rigfw/ota_transfer.hpp"
#include "righost/emulated_samd21_flash.hpp"
#include "righost/sodium_verifier.hpp"

namespace {

using rigfw::OtaStageStatus;

constexpr rigfw::OtaLayout layout = rigfw::joint_ota_layout;

// the input, read a field at a time (zeros past its end)
struct Reader {
  const std::uint8_t* data;
  std::size_t n;
  std::size_t at = 0;
  [[nodiscard]] bool more() const { return at < n; }
  std::uint8_t byte() { return at < n ? data[at++] : 0; }
  std::uint32_t u16() { return byte() | static_cast<std::uint32_t>(byte()) << 8; }
  std::uint32_t u32() { return u16() | u16() << 16; }
  std::vector<std::uint8_t> bytes(std::size_t k) {
    k = std::min(k, n - at);
    std::vector<std::uint8_t> b(data + at, data + at + k);
    at += k;
    return b;
  }
};

// the board as the factory leaves it: a 1.0.0 image in the primary slot, settings stored
const righost::EmulatedSamd21Flash& factory_flash() {
  static const righost::EmulatedSamd21Flash flash = [] {
    righost::EmulatedSamd21Flash f;
    std::vector<std::uint8_t> payload(1000);
    for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<std::uint8_t>(i * 37 + 11);
    const auto image = rig::ota::pack_image(payload, rigfw::OtaBoard::joint, {1, 0, 0}, std::nullopt);
    std::memcpy(f.memory.data() + layout.primary, image.data(), image.size());
    joint::Settings s;
    s.leg = 2;
    s.joint = 1;
    s.link_zero_counts = 4021;
    FUZZ_CHECK(joint::store_settings(f, layout.parameters, s) == righal::FlashResult::ok);
    f.erases = f.writes = f.pages_written = f.stalled_us = 0;
    return f;
  }();
  return flash;
}

void check_reply(const rigfw::OtaTransferReply& r, std::uint32_t announced) {
  FUZZ_CHECK(static_cast<std::uint8_t>(r.status) <= static_cast<std::uint8_t>(OtaStageStatus::not_on_trial));
  FUZZ_CHECK(r.next_offset <= announced);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t n) {
  static righost::EmulatedSamd21Flash flash;
  flash = factory_flash();
  righost::SodiumVerifier verifier;
  std::optional<rigfw::OtaTransfer> board(std::in_place, layout);
  std::uint32_t announced = 0; // the image size the last accepted start named
  Reader in{data, n};
  const auto parameters_unchanged = [&] {
    const auto& f = factory_flash().memory;
    return std::equal(f.begin() + layout.parameters, f.begin() + layout.parameters + layout.parameters_bytes,
                      flash.memory.begin() + layout.parameters);
  };

  for (int message = 0; message < 64 && in.more(); ++message) {
    switch (in.byte() % 9) {
      case 0: {
        const std::uint32_t image_bytes = in.u32() % (2 * layout.slot_bytes);
        const auto r = board->start(flash, image_bytes);
        if (r.status == OtaStageStatus::ok) announced = image_bytes;
        check_reply(r, announced);
        break;
      }
      case 1: {
        const bool anywhere = (in.byte() & 1) != 0;
        const std::uint32_t offset = anywhere ? in.u32() % (2 * layout.slot_bytes) : board->stager().next_offset();
        const auto chunk = in.bytes(in.byte());
        check_reply(board->chunk(flash, offset, chunk.data(), static_cast<std::uint32_t>(chunk.size())), announced);
        break;
      }
      case 2: check_reply(board->query(), announced); break;
      case 3: check_reply(board->finish(flash, rigfw::OtaBoard::joint, verifier, (in.byte() & 1) != 0), announced); break;
      case 4: {
        const auto s = board->stager().confirm(flash);
        FUZZ_CHECK(s == OtaStageStatus::ok || s == OtaStageStatus::not_on_trial || s == OtaStageStatus::flash_error);
        break;
      }
      case 5: {
        rigfw::OtaCheck c;
        (void)board->stager().request_rollback(flash, rigfw::OtaBoard::joint, verifier, c);
        break;
      }
      case 6: {
        // a reset: the bootloader runs, the app starts afresh (its RAM is gone)
        const bool power_was_on = flash.powered;
        const rigfw::BootResult r = rigfw::boot(flash, layout, rigfw::OtaBoard::joint, verifier);
        if (power_was_on && flash.powered)
          FUZZ_CHECK(r.outcome == rigfw::BootOutcome::run_confirmed || r.outcome == rigfw::BootOutcome::run_trial);
        else
          FUZZ_CHECK(r.outcome != rigfw::BootOutcome::no_image);
        flash.power_on();
        board.emplace(layout);
        announced = 0;
        break;
      }
      case 7: {
        const std::uint8_t k = in.byte();
        flash.operations_before_cut = k % 64;
        flash.tear_cut_operation = (k & 0x80) != 0;
        break;
      }
      case 8: {
        // a whole upload by the host, in chunks of a size from the input, as ota-push sends it
        const rigfw::OtaVersion v{static_cast<std::uint16_t>(in.byte() % 4), static_cast<std::uint16_t>(in.byte() % 4), 0};
        const std::uint32_t chunk_bytes = 1 + in.byte();
        const bool force = (in.byte() & 1) != 0;
        const auto image = rig::ota::pack_image(in.bytes(in.u16() % 3000), rigfw::OtaBoard::joint, v, std::nullopt);
        const auto image_bytes = static_cast<std::uint32_t>(image.size());
        auto r = board->start(flash, image_bytes);
        if (r.status == OtaStageStatus::ok) announced = image_bytes;
        check_reply(r, announced);
        for (std::uint32_t at = 0; r.status == OtaStageStatus::ok && at < image.size(); at += chunk_bytes) {
          const std::uint32_t k = std::min<std::uint32_t>(chunk_bytes, image_bytes - at);
          r = board->chunk(flash, at, image.data() + at, k);
          check_reply(r, announced);
        }
        if (r.status == OtaStageStatus::ok) check_reply(board->finish(flash, rigfw::OtaBoard::joint, verifier, force), announced);
        break;
      }
    }
    FUZZ_CHECK(flash.refused_writes == 0);
    FUZZ_CHECK(parameters_unchanged());
  }
  // and a final reset with the power on runs a whole image
  flash.power_on();
  const rigfw::BootResult r = rigfw::boot(flash, layout, rigfw::OtaBoard::joint, verifier);
  FUZZ_CHECK(r.outcome == rigfw::BootOutcome::run_confirmed || r.outcome == rigfw::BootOutcome::run_trial);
  FUZZ_CHECK(flash.refused_writes == 0 && parameters_unchanged());
  return 0;
}
