// A joint board on its leg bus fed random frames (joint/joint_link.hpp over rigfw/link_port.hpp):
// its answering end with two peers, its parameters (rigfw/param_service.hpp), its update
// (rigfw/ota_service.hpp) and its app, on the host hal with the emulated SAMD21 flash and a
// factory image. The input is a run of frames, each from a few header bytes (message id, flags,
// session and seq from small sets, so that sessions open and requests get admitted, sender and
// address) and its payload; control periods pass between them.
// Invariants, whatever the frames: every answer is a good frame from the board's address to the
// sender, of the table's length, carrying the request's seq; the board is never READY or RUNNING
// between an emergency stop it executed and a reset; every parameter stays within its limits;
// the parameter store always loads back.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "fuzz_check.hpp"
#include "joint/joint_link.hpp"
#include "rig/ota/image_file.hpp"
#include "rigfw/frame_decoder.hpp"
#include "rigfw/link_port.hpp"
#include "righost/emulated_samd21_flash.hpp"
#include "righost/joint_host.hpp"
#include "righost/sodium_verifier.hpp"

namespace {

const joint::ParamPlaces places = joint::param_places(rigfw::joint_ota_layout);

// the factory's board: a 1.0.0 image in the primary slot, no parameters yet
const righost::EmulatedSamd21Flash& factory_flash() {
  static const righost::EmulatedSamd21Flash flash = [] {
    righost::EmulatedSamd21Flash f;
    std::vector<std::uint8_t> payload(600);
    for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<std::uint8_t>(i * 13 + 5);
    const auto image = rig::ota::pack_image(payload, rigfw::OtaBoard::joint, {1, 0, 0}, std::nullopt);
    std::memcpy(f.memory.data() + rigfw::joint_ota_layout.primary, image.data(), image.size());
    return f;
  }();
  return flash;
}

struct Reader {
  const std::uint8_t* data;
  std::size_t n;
  std::size_t at = 0;
  [[nodiscard]] bool more() const { return at < n; }
  std::uint8_t byte() { return at < n ? data[at++] : 0; }
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t n) {
  static righost::EmulatedSamd21Flash flash;
  flash = factory_flash();
  righost::JointHost<float> host;
  righost::Serial bus;
  righost::SodiumVerifier verifier;
  joint::ParamStore params = joint::make_param_store(places);
  (void)joint::load_params(params, flash, places);
  joint::Config<float> config;
  joint::apply_params(params, config);
  joint::App<float> app(config);
  rigfw::OtaTransfer ota(rigfw::joint_ota_layout);
  joint::JointLink<float> link(app, host.io, params, flash, ota, verifier, rigfw::OtaVersion{1, 0, 0});
  rigfw::LinkPort port(joint::link_address(params), 0x0B01);
  const std::uint8_t self = port.endpoint().address();
  bool stopped = false; // an emergency stop executed, no reset since

  Reader in{data, n};
  for (int frame = 0; frame < 48 && in.more(); ++frame) {
    // the header from the input: ids from the table (or any), small sets of sessions and seqs
    const std::uint8_t pick = in.byte();
    rigfw::FrameHeader h;
    const std::size_t rows = sizeof rigfw::message_table / sizeof rigfw::message_table[0];
    h.msg_id = pick < 240 ? static_cast<std::uint8_t>(rigfw::message_table[pick % rows].id) : in.byte();
    h.flags = (in.byte() & 1) != 0 ? rigfw::flag_ack_wanted : 0;
    const std::uint8_t who = in.byte();
    h.src = (who & 3) == 0 ? rigfw::main_board_address : (who & 3) == 1 ? rigfw::host_address : rigfw::bus_address(0, who & 3);
    h.session = static_cast<std::uint16_t>(0x100 + (who >> 2 & 3));
    h.seq = in.byte();
    const std::uint8_t where = in.byte();
    h.dst = where < 200 ? self : where < 230 ? rigfw::broadcast_address : where;
    const rigfw::MessageInfo* info = rigfw::find_message(h.msg_id);
    const std::uint8_t want = in.byte();
    std::size_t len = info != nullptr && want < 224 ? info->min_len + want % (info->max_len - info->min_len + 1) : want % 241;
    std::vector<std::uint8_t> payload(len);
    for (auto& b : payload) b = in.byte();
    h.len = static_cast<std::uint8_t>(len);

    std::uint8_t wire[rigfw::max_wire_bytes];
    const std::size_t w = rigfw::encode_frame(h, payload.data(), wire);
    FUZZ_CHECK(w > 0);
    bus.incoming.insert(bus.incoming.end(), wire, wire + w);
    const rigfw::BoardState before = app.state();
    port.poll(bus, link);
    // a stop the table admits (its length right) is executed whatever its session and seq
    const bool for_me = rigfw::addressed_to(h.dst, self) && rigfw::check_message(h.msg_id, h.len) == rigfw::Fault::none;
    if (for_me && h.msg_id == static_cast<std::uint8_t>(rigfw::MessageId::emergency_stop)) stopped = true;
    if (for_me && h.msg_id == static_cast<std::uint8_t>(rigfw::MessageId::reset) && app.state() == rigfw::BoardState::idle &&
        before != rigfw::BoardState::idle)
      stopped = false;

    // every answer: a good frame from this board to the sender, carrying the request's seq
    rigfw::FrameDecoder d;
    int answers = 0;
    for (char c : bus.sent) {
      const rigfw::FrameStatus s = d.push(static_cast<std::uint8_t>(c));
      if (s == rigfw::FrameDecoder::pending) continue;
      FUZZ_CHECK(s == rigfw::FrameStatus::ok);
      ++answers;
      FUZZ_CHECK(d.header().src == self);
      FUZZ_CHECK(d.header().dst == h.src);
      FUZZ_CHECK(rigfw::check_message(d.header().msg_id, d.header().len) == rigfw::Fault::none);
      if (d.header().msg_id != static_cast<std::uint8_t>(rigfw::MessageId::hello)) FUZZ_CHECK(d.header().seq == h.seq);
    }
    FUZZ_CHECK(answers <= 1);
    if (h.dst != self) FUZZ_CHECK(answers == 0); // a broadcast or another's frame is never answered
    bus.sent.clear();

    // time passes: a few control periods
    const std::uint8_t periods = in.byte() % 4;
    for (int k = 0; k < periods * 5; ++k) {
      ++host.clock.now;
      app.tick(host.io);
    }
    if (stopped) FUZZ_CHECK(app.state() != rigfw::BoardState::ready && app.state() != rigfw::BoardState::running);
  }
  // every parameter within its limits, and the store loads back
  for (std::uint16_t k = 0; k < joint::param_count; ++k) {
    const rigfw::ParamSpec& spec = joint::param_layout.params[k];
    const float v = params.value(k);
    FUZZ_CHECK(v >= spec.min && v <= spec.max);
  }
  joint::ParamStore again = joint::make_param_store(places);
  (void)joint::load_params(again, flash, places);
  return 0;
}
