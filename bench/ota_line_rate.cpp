// The chunked image push to one emulated joint board (righost/emulated_leg_boards.hpp: its flash
// stalling its CPU 6 ms a row erased and 2.5 ms a page written) over an emulated full-duplex UART
// at BAUD (8N1, each byte 10 bit times, righost/half_duplex_bus.hpp one each way), the host
// pipelining its chunks (rig/ota/pipelined_push.hpp) and writing whenever its UART has less than
// a frame queued, as a host's serial driver would. In emulated time: deterministic, whatever the
// machine. Prints the image bytes, the emulated seconds, the delivered rate as a share of the line
// rate (BAUD / 10 bytes a second), and where the rest went (the frames' own bytes, the questions,
// the start and finish). usage: bench-ota-line-rate [PAYLOAD_BYTES] [BAUD] [CHUNK_BYTES]
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "rig/ota/image_file.hpp"
#include "rig/ota/pipelined_push.hpp"
#include "rigfw/boot_loader.hpp"
#include "rigfw/frame_decoder.hpp"
#include "rigfw/link_requester.hpp"
#include "righost/emulated_leg_boards.hpp"
#include "righost/half_duplex_bus.hpp"

namespace {

// the board's UART: it reads what the host's wire brings and writes onto its own wire
struct SplitLine final : righal::Serial {
  righal::Serial* rx = nullptr;
  righal::Serial* tx = nullptr;
  int read() override { return rx->read(); }
  std::size_t write(const char* d, std::size_t n) override { return tx->write(d, n); }
};

} // namespace

int main(int argc, char** argv) {
  const std::uint32_t payload_bytes = argc > 1 ? static_cast<std::uint32_t>(std::atol(argv[1])) : 100000;
  const std::uint32_t baud = argc > 2 ? static_cast<std::uint32_t>(std::atol(argv[2])) : 115200;
  const std::uint32_t chunk = argc > 3 ? static_cast<std::uint32_t>(std::atol(argv[3])) : 236;
  std::vector<std::uint8_t> payload(payload_bytes);
  std::uint32_t seed = 20261224;
  for (auto& b : payload) b = static_cast<std::uint8_t>((seed = seed * 1664525u + 1013904223u) >> 24);
  const std::vector<std::uint8_t> image = rig::ota::pack_image(payload, rigfw::OtaBoard::joint, {1, 1, 0}, std::nullopt);

  // host -> board and board -> host, each its own wire
  righost::HalfDuplexBus down(baud), up(baud);
  auto& host_tx = down.attach();
  auto& board_rx = down.attach();
  auto& board_tx = up.attach();
  auto& host_rx = up.attach();
  SplitLine line;
  line.rx = &board_rx;
  line.tx = &board_tx;
  righost::EmulatedJointBoard<float> board(line, 0, 1);
  board.boot(0x0100);
  (void)board.app->command(board.io, rigfw::BoardEvent::stop); // stopped: it takes an update

  rigfw::LinkRequester end(rigfw::host_address, rigfw::leg_board_address(0, 1), 0x4242);
  rigfw::FrameDecoder decoder;
  rig::ota::PipelinedPush push(image, chunk, {});
  const std::uint64_t frame_ns = 10'000'000'000ull / baud * (chunk + 30); // a chunk's frame on the wire, about
  std::uint64_t now_us = 0, wire_bytes = 0, question_bytes = 0, chunk_frames = 0;
  bool greeted = false;
  std::uint64_t asked_at = 0, start_done_us = 0, last_chunk_us = 0;
  std::uint8_t wire[rigfw::max_wire_bytes];
  const auto send = [&](std::size_t n) {
    host_tx.write(reinterpret_cast<const char*>(wire), n);
    wire_bytes += n;
  };
  send(end.hello(wire));
  asked_at = now_us;
  while (!push.done() && !push.failed() && now_us < 600'000'000) {
    now_us += 10;
    down.advance(now_us);
    up.advance(now_us);
    board.run(static_cast<std::uint32_t>(now_us));
    // what came back
    for (int c; (c = host_rx.read()) >= 0;) {
      if (decoder.push(static_cast<std::uint8_t>(c)) != rigfw::FrameStatus::ok) continue;
      const rigfw::LinkResponse r = end.receive(decoder.header(), decoder.payload());
      if (r.result == rigfw::LinkResult::greeted) greeted = true;
      rig::ota::BusProgress p;
      if (r.result == rigfw::LinkResult::done && rig::ota::read_progress({r.payload, r.len}, p)) {
        push.answered(p);
        if (start_done_us == 0) start_done_us = now_us;
      }
    }
    if (!greeted) continue;
    if (end.waiting() && now_us - asked_at > 200'000) {
      end.give_up();
      push.lost();
    }
    // the host writes while its UART has less than a frame queued
    while (host_tx.pending() * 10'000'000'000ull / baud < frame_ns) {
      const auto s = push.next();
      if (!s) break;
      const std::size_t n = end.request(s->request.id, s->request.payload.data(), static_cast<std::uint8_t>(s->request.payload.size()), s->answered, wire);
      send(n);
      if (s->answered) {
        asked_at = now_us;
        if (s->request.id != rigfw::MessageId::ota_start && s->request.id != rigfw::MessageId::ota_finish) question_bytes += n;
      } else {
        ++chunk_frames;
        last_chunk_us = now_us;
      }
    }
  }
  if (!push.done()) {
    std::fprintf(stderr, "bench-ota-line-rate: the push did not end: %s\n", push.error().c_str());
    return 1;
  }
  const double staging_stall_s = board.flash.stalled_us * 1e-6;
  righost::SodiumVerifier verifier;
  const rigfw::BootResult staged = rigfw::boot(board.flash, rigfw::joint_ota_layout, rigfw::OtaBoard::joint, verifier);
  const double seconds = now_us * 1e-6, line_rate = baud / 10.0;
  const double rate = image.size() / seconds;
  std::printf("image_bytes %zu\nbaud %u\nchunk_bytes %u\nemulated_s %.3f\n", image.size(), baud, chunk, seconds);
  std::printf("delivered_bytes_per_s %.0f\nline_bytes_per_s %.0f\nshare_of_line_rate %.4f\n", rate, line_rate, rate / line_rate);
  std::printf("wire_bytes_down %llu\nchunk_frames %llu\nframing_share %.4f\nquestion_share %.4f\n", static_cast<unsigned long long>(wire_bytes),
              static_cast<unsigned long long>(chunk_frames), 1.0 - double(image.size()) / double(wire_bytes - question_bytes),
              double(question_bytes) / double(wire_bytes));
  std::printf("start_s %.4f\nafter_last_chunk_s %.4f\nbytes_resent %lld\nflash_stall_s %.3f\nstaged_boots_new %d\n", start_done_us * 1e-6,
              (now_us - last_chunk_us) * 1e-6, static_cast<long long>(push.bytes_sent()) - static_cast<long long>(image.size()),
              staging_stall_s, staged.outcome == rigfw::BootOutcome::run_trial && staged.header.version == rigfw::OtaVersion{1, 1, 0});
  return 0;
}
