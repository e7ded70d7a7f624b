// The update pushed in chunks over the bus (rigfw/ota_service.hpp through the boards' handlers),
// from the host through the main board's routing and a leg bus at 1 Mbit/s, in emulated time: a
// joint refuses it while running; stopped, it stages the image, and its next boot runs it on
// trial. The link cut at every chunk, the request or its answer lost: the host asks the board
// where it is and goes on from there, so the bytes sent stay within the image and one chunk a cut.
// The board side of issue 15's bus transport; ota-push's host side is not written yet. CI.
#include <doctest/doctest.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "firmware/board_requests.hpp"
#include "firmware/robot_boards.hpp"
#include "rig/ota/image_file.hpp"
#include "rigfw/boot_loader.hpp"
#include "rigfw/ota_service.hpp"

using leg_bus_test::Host;
using leg_bus_test::Robot;
using rigfw::LinkResult;
using rigfw::MessageId;

namespace {

constexpr std::uint32_t chunk_bytes = 232; // ota_chunk's 236 less a 4-byte margin

struct Progress {
  rigfw::OtaStageStatus status;
  std::uint32_t next_offset;
  rigfw::OtaCheck check;
};
Progress progress_of(const std::vector<std::uint8_t>& p) {
  REQUIRE(p.size() == rigfw::ota_progress_bytes);
  return {static_cast<rigfw::OtaStageStatus>(p[0]), rigfw::detail::get_u32(p.data() + 1), static_cast<rigfw::OtaCheck>(p[5])};
}

std::vector<std::uint8_t> u32_bytes(std::uint32_t v) { return {std::uint8_t(v), std::uint8_t(v >> 8), std::uint8_t(v >> 16), std::uint8_t(v >> 24)}; }

// the host's push: start, the chunks at the board's offset, finish; a request whose answer does
// not come is followed by a query. `cut`: the chunk (by count sent) whose request, or answer, the
// link loses. Returns the image bytes sent in chunks.
std::uint64_t push(Host& h, std::size_t end, const std::vector<std::uint8_t>& image, std::optional<int> cut, bool lose_answer) {
  auto ask = [&](MessageId id, const std::vector<std::uint8_t>& p) {
    const auto got = h.ask(end, id, p);
    if (got.first == LinkResult::done) return std::optional<Progress>(progress_of(h.payload));
    h.ends[end].give_up();
    REQUIRE(h.ask(end, MessageId::ota_query).first == LinkResult::done); // the link is back
    return std::optional<Progress>();
  };
  REQUIRE(h.ask(end, MessageId::ota_start, u32_bytes(static_cast<std::uint32_t>(image.size()))).first == LinkResult::done);
  Progress p = progress_of(h.payload);
  REQUIRE(p.status == rigfw::OtaStageStatus::ok);
  std::uint64_t sent = 0;
  for (int k = 0; p.next_offset < image.size(); ++k) {
    const std::uint32_t at = p.next_offset;
    const std::uint32_t n = std::min<std::uint32_t>(chunk_bytes, static_cast<std::uint32_t>(image.size()) - at);
    std::vector<std::uint8_t> chunk = u32_bytes(at);
    chunk.insert(chunk.end(), image.begin() + at, image.begin() + at + n);
    if (cut && *cut == k) (lose_answer ? h.lose_next_answer : h.lose_next_request) = true;
    sent += n;
    const std::optional<Progress> answer = ask(MessageId::ota_chunk, chunk);
    p = answer ? *answer : progress_of(h.payload); // after a cut: the query's
    REQUIRE(p.status == rigfw::OtaStageStatus::ok);
  }
  REQUIRE(h.ask(end, MessageId::ota_finish, {0}).first == LinkResult::done);
  p = progress_of(h.payload);
  CHECK(p.status == rigfw::OtaStageStatus::ok);
  CHECK(p.check == rigfw::OtaCheck::ok);
  return sent;
}

std::vector<std::uint8_t> new_image() {
  std::vector<std::uint8_t> payload(3000);
  for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<std::uint8_t>(i * 131 + 7);
  return rig::ota::pack_image(payload, rigfw::OtaBoard::joint, {1, 1, 0}, std::nullopt);
}

// a robot whose boards the host has stopped, and the host greeted by leg 1's joint 1
struct Stopped {
  Robot r;
  Host h{r};
  std::size_t main = h.add(rigfw::main_board_address);
  std::size_t joint = h.add(rigfw::leg_board_address(1, 1));
  Stopped() {
    REQUIRE(h.greet(main) == LinkResult::greeted);
    r.run_for(50'000);
    const rigfw::FrameHeader stop{rigfw::wire_version, 0, h.ends[main].session(), 0, rigfw::broadcast_address, rigfw::host_address,
                                  static_cast<std::uint8_t>(MessageId::emergency_stop), 0};
    std::uint8_t wire[rigfw::max_wire_bytes];
    h.write(wire, rigfw::encode_frame(stop, nullptr, wire));
    r.run_for(20'000);
    REQUIRE(r.leg[1]->joint1.app->state() == rigfw::BoardState::emergency);
    REQUIRE(h.greet(joint) == LinkResult::greeted);
  }
};

void check_boots_new(Robot& r) {
  righost::SodiumVerifier verifier;
  const rigfw::BootResult b = rigfw::boot(r.leg[1]->joint1.flash, rigfw::joint_ota_layout, rigfw::OtaBoard::joint, verifier);
  CHECK(b.outcome == rigfw::BootOutcome::run_trial);
  CHECK(b.header.version == rigfw::OtaVersion{1, 1, 0});
}

} // namespace

TEST_CASE("ota over the bus: refused while the joint runs; stopped, staged through the main board, and run on trial at the next boot") {
  {
    Robot r;
    Host h(r);
    const std::size_t main = h.add(rigfw::main_board_address);
    const std::size_t joint = h.add(rigfw::leg_board_address(1, 1));
    REQUIRE(h.greet(main) == LinkResult::greeted);
    r.run_for(50'000);
    REQUIRE(r.leg[1]->joint1.app->state() == rigfw::BoardState::running);
    REQUIRE(h.greet(joint) == LinkResult::greeted);
    const auto refused = h.ask(joint, MessageId::ota_start, u32_bytes(4000));
    CHECK(refused.first == LinkResult::refused);
    CHECK(h.ask(joint, MessageId::ota_query).first == LinkResult::done); // a query is always answered
  }
  Stopped s;
  const std::vector<std::uint8_t> image = new_image();
  const std::uint32_t at = s.r.now_us;
  CHECK(push(s.h, s.joint, image, std::nullopt, false) == image.size());
  const std::uint32_t took_us = s.r.now_us - at;
  check_boots_new(s.r);
  // a chunk a cycle, as the routed slot fits once in each cycle's idle time
  CHECK(took_us < (image.size() / chunk_bytes + 5) * s.r.config.bus.cycle_us);
  MESSAGE("ota over the bus: " << image.size() << " bytes in " << took_us / 1000.0 << " ms of emulated time ("
                               << image.size() / (took_us * 1e-6) / 1000 << " kB/s through a 1 Mbit/s leg bus)");
}

TEST_CASE("ota over the bus: a cut at every chunk, request or answer lost, resumes from the board's offset") {
  const std::vector<std::uint8_t> image = new_image();
  const int chunks = static_cast<int>((image.size() + chunk_bytes - 1) / chunk_bytes);
  int tried = 0;
  for (const bool lose_answer : {false, true})
    for (int cut = 0; cut < chunks; ++cut) {
      CAPTURE(cut);
      CAPTURE(lose_answer);
      Stopped s;
      const std::uint64_t sent = push(s.h, s.joint, image, cut, lose_answer);
      CHECK(sent <= image.size() + chunk_bytes);
      check_boots_new(s.r);
      ++tried;
    }
  CHECK(tried == 2 * chunks);
  MESSAGE("ota over the bus: " << tried << " cut points, the image's " << chunks << " chunks each losing the request and then the answer");
}
