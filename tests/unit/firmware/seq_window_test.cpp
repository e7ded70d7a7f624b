// Idempotent receive: each (session, seq) executed once, across seq wrap-around, late and repeated
// frames, and restarts of either side. The window at work in both ends of a link, over a lossy
// link, is link_test.cpp's. CI.
#include <doctest/doctest.h>

#include <vector>

#include "rigfw/seq_window.hpp"

using rigfw::Admission;
using rigfw::Fault;

namespace {
Admission admit(rigfw::SeqWindow& w, uint16_t session, uint16_t seq) {
  Fault f = Fault::none;
  return w.admit(session, seq, f);
}
Fault refusal(rigfw::SeqWindow& w, uint16_t session, uint16_t seq) {
  Fault f = Fault::none;
  REQUIRE(w.admit(session, seq, f) == Admission::refuse);
  return f;
}
} // namespace

TEST_CASE("seq window: nothing before HELLO, then each seq once, its reply kept for repeats") {
  rigfw::SeqWindow w;
  CHECK(refusal(w, 7, 0) == Fault::no_session);
  w.open(7, 100);
  CHECK(admit(w, 7, 100) == Admission::execute);
  w.record(100, Fault::out_of_range);
  CHECK(admit(w, 7, 100) == Admission::repeat);
  CHECK(w.reply(100) == Fault::out_of_range);
  CHECK(admit(w, 7, 101) == Admission::execute);
  CHECK(refusal(w, 8, 102) == Fault::stale_session);
  // seqs before the HELLO's next_seq: never executed, whether inside the window or older
  CHECK(admit(w, 7, 99) == Admission::repeat);
  CHECK(w.reply(99) == Fault::stale_seq);
  CHECK(refusal(w, 7, 50) == Fault::stale_seq);
}

TEST_CASE("seq window: a late frame inside the window executes once, an older one never") {
  rigfw::SeqWindow w;
  w.open(1, 0);
  for (uint16_t s : {0, 1, 2, 5, 6}) CHECK(admit(w, 1, s) == Admission::execute);
  CHECK(admit(w, 1, 4) == Admission::execute); // late, not seen
  CHECK(admit(w, 1, 4) == Admission::repeat);
  CHECK(admit(w, 1, 3) == Admission::execute);
  CHECK(admit(w, 1, 40) == Admission::execute); // a jump of 34: 0..8 fall out
  CHECK(refusal(w, 1, 8) == Fault::stale_seq);
  CHECK(admit(w, 1, 9) == Admission::execute); // 31 behind: still inside
  CHECK(admit(w, 1, 9) == Admission::repeat);
}

TEST_CASE("seq window: across the wrap from 65535 to 0 every seq executes once") {
  rigfw::SeqWindow w;
  w.open(3, 65500);
  std::vector<int> executed(65536, 0);
  uint16_t s = 65500;
  for (int k = 0; k < 200; ++k, ++s) {
    if (admit(w, 3, s) == Admission::execute) ++executed[s];
    // each frame repeated, and the one ten back once more
    if (admit(w, 3, s) == Admission::execute) ++executed[s];
    const auto back = static_cast<uint16_t>(s - 10);
    if (k >= 10 && admit(w, 3, back) == Admission::execute) ++executed[back];
  }
  int once = 0;
  for (int e : executed) {
    CHECK(e <= 1);
    once += e;
  }
  CHECK(once == 200);
}
