// The pipelined chunk push (rig/ota/pipelined_push.hpp) against a board's transfer
// (rigfw/ota_service.hpp over the emulated flash), frames delivered in order over a link that
// holds three, so chunks go on while a question is out; some lost: a lost chunk is found by the
// next question and sent again from the board's offset; a lost answer is asked again; a lost
// finish's answer is asked about. The image staged each time verifies. CI.
#include "ota_board.hpp"

#include <algorithm>
#include <deque>

#include "rig/ota/pipelined_push.hpp"
#include "rigfw/ota_service.hpp"

namespace {

struct Losses {
  std::set<int> chunks;  // the chunks (by count sent) that never reach the board
  std::set<int> answers; // the questions (by count) whose answer never reaches the host
};

// the push to a fresh board over a link that holds `in_flight` frames (the oldest reaches the
// board when it is full, or when the push has nothing to send): questions stay out while chunks
// follow them. The image bytes it sent.
std::uint64_t push_through(const std::vector<uint8_t>& image, const Losses& losses, std::size_t in_flight = 3) {
  ota_test::Board b(ota_test::image_of(5000, {1, 0, 0}, 1));
  rigfw::OtaTransfer ota(b.layout);
  rig::ota::PipelinedPush push(image, 232, {false, 4, 8, 5});
  int chunks = 0, questions = 0;
  bool waited = false; // a chunk went while a question was out
  std::deque<rig::ota::PipelinedPush::Send> link;
  std::uint8_t reply[rigfw::max_payload_bytes];
  for (int guard = 0; !push.done() && !push.failed(); ++guard) {
    REQUIRE(guard < 20000);
    auto s = link.size() < in_flight ? push.next() : std::nullopt;
    if (s) {
      if (!s->answered && std::any_of(link.begin(), link.end(), [](const auto& f) { return f.answered; })) waited = true;
      link.push_back(std::move(*s));
      continue;
    }
    REQUIRE_FALSE(link.empty());
    const rig::ota::PipelinedPush::Send f = std::move(link.front());
    link.pop_front();
    const auto& q = f.request;
    if (!f.answered && losses.chunks.count(chunks++) > 0) continue;
    const rigfw::LinkAnswer a = rigfw::answer_ota(ota, b.flash, rigfw::OtaBoard::joint, b.verifier, q.id, q.payload.data(),
                                                  static_cast<uint8_t>(q.payload.size()), false, reply);
    if (!f.answered) continue;
    if (losses.answers.count(questions++) > 0) {
      push.lost();
      continue;
    }
    rig::ota::BusProgress p;
    REQUIRE(rig::ota::read_progress({reply, a.reply_len}, p));
    push.answered(p);
  }
  CHECK_MESSAGE(push.done(), push.error());
  if (in_flight > 1) CHECK(waited);
  const rigfw::BootResult r = rigfw::boot(b.flash, b.layout, rigfw::OtaBoard::joint, b.verifier);
  CHECK(r.outcome == rigfw::BootOutcome::run_trial);
  CHECK(b.primary_holds(image));
  return push.bytes_sent();
}

} // namespace

TEST_CASE("pipelined push: every chunk once on a clean link; a lost chunk sent again from the board's offset") {
  const auto image = ota_test::image_of(9000, {1, 1, 0}, 2);
  CHECK(push_through(image, {}) == image.size());
  const int chunks = static_cast<int>((image.size() + 231) / 232);
  for (int lost = 0; lost < chunks; ++lost) {
    CAPTURE(lost);
    // the chunks from the lost one to the next question are sent again: at most query_every + ahead
    CHECK(push_through(image, {{lost}, {}}) <= image.size() + 12 * 232);
  }
}

TEST_CASE("pipelined push: a lost answer is asked again, a lost finish's answer asked about") {
  const auto image = ota_test::image_of(9000, {1, 1, 0}, 3);
  const int questions = 2 + static_cast<int>(image.size() / 232 / 4) + 1;
  for (int lost = 0; lost < questions; ++lost) {
    CAPTURE(lost);
    CHECK(push_through(image, {{}, {lost}}) == image.size());
  }
}
