// The chunked transfer's board side (rigfw/ota_transfer.hpp) over an in-process link that is cut:
// the host follows the board's next offset, so every cut costs at most one chunk again.
#include "ota_board.hpp"
#include "rigfw/ota_service.hpp"
#include "rigfw/ota_transfer.hpp"

using namespace ota_test;

namespace {

const auto old_image = image_of(20000, {1, 3, 2}, 1);
const auto new_image = image_of(23500, {1, 4, 0}, 2);
constexpr uint32_t chunk_bytes = 200; // room in a 240-byte bus payload for the offset and framing

enum class Cut { request_lost, reply_lost };

// The host's loop: send the chunk at the board's offset; on a cut link (`cut_at` chunks sent, one
// cut each), reconnect and ask where the board is. Returns the payload bytes sent.
uint64_t push(Board& b, rigfw::OtaTransfer& t, const std::vector<uint32_t>& cut_at, Cut how) {
  const uint32_t size = static_cast<uint32_t>(new_image.size());
  REQUIRE(t.start(b.flash, size).status == rigfw::OtaStageStatus::ok);
  uint64_t sent = 0;
  uint32_t chunks = 0, offset = 0;
  size_t next_cut = 0;
  while (offset < size) {
    const uint32_t n = std::min(chunk_bytes, size - offset);
    sent += n;
    const bool cut = next_cut < cut_at.size() && cut_at[next_cut] == chunks;
    ++chunks;
    if (cut) {
      ++next_cut;
      if (how == Cut::reply_lost) (void)t.chunk(b.flash, offset, new_image.data() + offset, n);
      // the link is back: where is the board?
      const auto q = t.query();
      REQUIRE(q.status == rigfw::OtaStageStatus::ok);
      offset = q.next_offset;
      continue;
    }
    const auto r = t.chunk(b.flash, offset, new_image.data() + offset, n);
    REQUIRE(r.status == rigfw::OtaStageStatus::ok);
    offset = r.next_offset;
  }
  const auto f = t.finish(b.flash, rigfw::OtaBoard::joint, b.verifier, false);
  CHECK(f.status == rigfw::OtaStageStatus::ok);
  CHECK(f.check == rigfw::OtaCheck::ok);
  return sent;
}

} // namespace

TEST_CASE("ota transfer: a link cut at every chunk resumes from the board's offset") {
  const uint32_t chunks = static_cast<uint32_t>((new_image.size() + chunk_bytes - 1) / chunk_bytes);
  int cut_points = 0;
  for (const Cut how : {Cut::request_lost, Cut::reply_lost}) {
    for (uint32_t k = 0; k < chunks; ++k) {
      Board b(old_image);
      rigfw::OtaTransfer t(b.layout);
      const uint64_t sent = push(b, t, {k}, how);
      CHECK(sent <= new_image.size() + chunk_bytes);
      CHECK(b.phase() == rigfw::BootPhase::test_pending);
      ++cut_points;
    }
  }
  MESSAGE(cut_points << " link cuts (" << chunks << " chunks, request or reply lost), each resumed");
  // a cut at every other chunk: still at most one chunk again per cut
  std::vector<uint32_t> many;
  for (uint32_t k = 0; k < 2 * chunks; k += 2) many.push_back(k);
  for (const Cut how : {Cut::request_lost, Cut::reply_lost}) {
    Board b(old_image);
    rigfw::OtaTransfer t(b.layout);
    const uint64_t sent = push(b, t, many, how);
    CHECK(sent <= new_image.size() + chunk_bytes * many.size());
    REQUIRE(rigfw::boot(b.flash, b.layout, rigfw::OtaBoard::joint, b.verifier).outcome == rigfw::BootOutcome::run_trial);
    CHECK(b.primary_holds(new_image));
  }
}

TEST_CASE("ota transfer: repeats are acknowledged, gaps refused, both with the offset wanted") {
  Board b(old_image);
  rigfw::OtaTransfer t(b.layout);
  CHECK(t.chunk(b.flash, 0, new_image.data(), 10).status == rigfw::OtaStageStatus::not_started);
  REQUIRE(t.start(b.flash, static_cast<uint32_t>(new_image.size())).next_offset == 0);
  REQUIRE(t.chunk(b.flash, 0, new_image.data(), 300).next_offset == 300);
  auto r = t.chunk(b.flash, 100, new_image.data() + 100, 100); // a repeat
  CHECK(r.status == rigfw::OtaStageStatus::ok);
  CHECK(r.next_offset == 300);
  r = t.chunk(b.flash, 250, new_image.data() + 250, 100); // overlaps: the new 50 bytes taken
  CHECK(r.status == rigfw::OtaStageStatus::ok);
  CHECK(r.next_offset == 350);
  r = t.chunk(b.flash, 500, new_image.data() + 500, 100); // past a gap
  CHECK(r.status == rigfw::OtaStageStatus::wrong_offset);
  CHECK(r.next_offset == 350);
  CHECK(t.query().next_offset == 350);
}


namespace {

// one request through the board's OTA service (rigfw/ota_service.hpp), `repeat` as the link says
// (the same seq again: its answer was lost); the ota_progress answer's status and next offset
std::pair<rigfw::OtaStageStatus, uint32_t> ask(Board& b, rigfw::OtaTransfer& t, rigfw::MessageId id, const std::vector<uint8_t>& payload,
                                               bool repeat) {
  uint8_t reply[rigfw::max_payload_bytes];
  const rigfw::LinkAnswer a = rigfw::answer_ota(t, b.flash, rigfw::OtaBoard::joint, b.verifier, id, payload.data(),
                                                static_cast<uint8_t>(payload.size()), repeat, reply);
  REQUIRE(a.fault == rigfw::Fault::none);
  REQUIRE(a.reply_len == rigfw::ota_progress_bytes);
  return {static_cast<rigfw::OtaStageStatus>(reply[0]), rigfw::detail::get_u32(reply + 1)};
}

} // namespace

TEST_CASE("ota transfer: a repeated finish, confirm or rollback (its answer lost) is answered as the first one was, not done again") {
  Board b(old_image);
  rigfw::OtaTransfer t(b.layout);
  const uint32_t size = static_cast<uint32_t>(new_image.size());
  std::vector<uint8_t> start(4);
  rigfw::detail::put_u32(start.data(), size);
  REQUIRE(ask(b, t, rigfw::MessageId::ota_start, start, false).first == rigfw::OtaStageStatus::ok);
  for (uint32_t at = 0; at < size; at += chunk_bytes) {
    const uint32_t n = std::min(chunk_bytes, size - at);
    std::vector<uint8_t> c(4);
    rigfw::detail::put_u32(c.data(), at);
    c.insert(c.end(), new_image.begin() + at, new_image.begin() + at + n);
    REQUIRE(ask(b, t, rigfw::MessageId::ota_chunk, c, false).first == rigfw::OtaStageStatus::ok);
  }
  // the finish marks the image; its repeat says ok again (not the not_started of a second finish)
  CHECK(ask(b, t, rigfw::MessageId::ota_finish, {0}, false) == std::pair{rigfw::OtaStageStatus::ok, size});
  const auto writes = b.flash.writes;
  CHECK(ask(b, t, rigfw::MessageId::ota_finish, {0}, true) == std::pair{rigfw::OtaStageStatus::ok, size});
  CHECK(b.flash.writes == writes);
  CHECK(b.phase() == rigfw::BootPhase::test_pending);
  // on trial, its self-test not passed: the host's confirm is refused, and so is its repeat
  REQUIRE(rigfw::boot(b.flash, b.layout, rigfw::OtaBoard::joint, b.verifier).outcome == rigfw::BootOutcome::run_trial);
  rigfw::OtaTransfer after(b.layout);
  after.self_test() = rigfw::OtaSelfTest(true, false, 200, true);
  CHECK(ask(b, after, rigfw::MessageId::ota_confirm, {}, false).first == rigfw::OtaStageStatus::not_tested);
  CHECK(ask(b, after, rigfw::MessageId::ota_confirm, {}, true).first == rigfw::OtaStageStatus::not_tested);
  CHECK(b.phase() == rigfw::BootPhase::trial);
  // passed and waiting for the host: confirmed, and the repeat says ok
  struct Tel {
    rigfw::LegFault fault = rigfw::LegFault::none;
    uint32_t periods = 0;
  } tel;
  for (; tel.periods <= 200; ++tel.periods) (void)after.self_test().step(tel, after.stager(), b.flash);
  REQUIRE(after.self_test().state() == rigfw::SelfTestState::awaiting_confirm);
  CHECK(ask(b, after, rigfw::MessageId::ota_confirm, {}, false).first == rigfw::OtaStageStatus::ok);
  CHECK(ask(b, after, rigfw::MessageId::ota_confirm, {}, true).first == rigfw::OtaStageStatus::ok);
  CHECK(b.phase() == rigfw::BootPhase::idle);
  CHECK(after.self_test().state() == rigfw::SelfTestState::passed);
  // with nothing on trial, a confirm is refused
  CHECK(ask(b, after, rigfw::MessageId::ota_confirm, {}, false).first == rigfw::OtaStageStatus::not_on_trial);
  // the rollback marks the kept image; its repeat says ok, not busy
  CHECK(ask(b, after, rigfw::MessageId::ota_rollback, {}, false).first == rigfw::OtaStageStatus::ok);
  CHECK(ask(b, after, rigfw::MessageId::ota_rollback, {}, true).first == rigfw::OtaStageStatus::ok);
  CHECK(b.phase() == rigfw::BootPhase::test_pending);
}
