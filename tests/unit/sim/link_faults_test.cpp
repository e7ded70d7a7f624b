// sim-run --serve's seeded link faults (lib/src/sim/link_faults.hpp): whole frames lost at the rate
// asked, one bit flipped in a flipped one, a delay in emulated time, text lines as units on a text
// link, and the spec's parsing. CI.
#include <doctest/doctest.h>

#include <string>

#include "rig/io/error.hpp"
#include "sim/link_faults.hpp"

using rig::sim::LinkFaults;
using rig::sim::LinkFaultSpec;

TEST_CASE("link faults: whole frames lost at the rate asked, the rest unchanged and in order") {
  LinkFaultSpec spec;
  spec.drop = 0.1;
  spec.seed = 42;
  LinkFaults f(spec);
  std::string sent, got;
  int frames = 0;
  for (int k = 0; k < 10000; ++k) {
    // a frame of a few bytes, one of them 0x0A (no unit end on a binary link), then its 0x00
    const std::string frame = std::string("\x05\x0A") + static_cast<char>(1 + k % 250) + std::string(1, '\0');
    sent += frame;
    got += f.pass(LinkFaults::to_board, frame, k * 1e-3);
    ++frames;
  }
  // every frame that came is one that was sent, whole
  CHECK(got.size() % 4 == 0);
  const double lost = 1.0 - static_cast<double>(got.size() / 4) / frames;
  CHECK(lost == doctest::Approx(0.1).epsilon(0.15));
  CHECK(f.dropped() == static_cast<std::uint64_t>(frames - static_cast<int>(got.size() / 4)));
  for (std::size_t k = 0; k < got.size(); k += 4) CHECK(got.substr(k, 2) == "\x05\x0A");
}

TEST_CASE("link faults: a flipped frame differs in exactly one bit; a delay holds frames in emulated time") {
  LinkFaultSpec spec;
  spec.flip = 1;
  spec.delay_s = 0.005;
  LinkFaults f(spec);
  const std::string frame = "\x11\x22\x33\x44";
  const std::string whole = frame + std::string(1, '\0');
  CHECK(f.pass(LinkFaults::to_host, whole.substr(0, 3), 0).empty()); // not whole yet
  CHECK(f.pass(LinkFaults::to_host, whole.substr(3), 0.001).empty()); // whole, held 5 ms
  CHECK(f.holding());
  CHECK(f.pass(LinkFaults::to_host, "", 0.0055).empty());
  const std::string out = f.pass(LinkFaults::to_host, "", 0.006);
  REQUIRE(out.size() == whole.size());
  CHECK_FALSE(f.holding());
  int bits = 0;
  for (std::size_t k = 0; k < out.size(); ++k) bits += __builtin_popcount(static_cast<unsigned char>(out[k] ^ whole[k]));
  CHECK(bits == 1);
  CHECK(f.flipped() == 1);
}

TEST_CASE("link faults: text lines are the units on a text link; the spec parsed, a bad one refused") {
  LinkFaultSpec spec = rig::sim::parse_link_faults("drop=1");
  spec.unit_end = '\n';
  LinkFaults f(spec);
  CHECK(f.pass(LinkFaults::to_board, "start\nstate\n", 0).empty());
  CHECK(f.dropped() == 2);
  const LinkFaultSpec s = rig::sim::parse_link_faults("flip=0.01,delay=0.002,seed=9,drop=0.1");
  CHECK(s.flip == 0.01);
  CHECK(s.delay_s == 0.002);
  CHECK(s.seed == 9);
  CHECK(s.drop == 0.1);
  for (const char* bad : {"drop=2", "lose=0.1", "delay=-1", "seed=1.5", "seed=1e20", "drop", "way=up"})
    CHECK_THROWS_AS(rig::sim::parse_link_faults(bad), rig::Error);
}

TEST_CASE("link faults: one way only; a flip never touches the byte that ends a frame") {
  LinkFaultSpec spec = rig::sim::parse_link_faults("flip=1,way=out");
  LinkFaults f(spec);
  const std::string frame = std::string("\x01\x02", 2) + std::string(1, '\0');
  CHECK(f.pass(LinkFaults::to_board, frame, 0) == frame); // in: untouched
  for (int k = 0; k < 200; ++k) {
    const std::string out = f.pass(LinkFaults::to_host, frame, 0);
    REQUIRE(out.size() == 3);
    CHECK(out[2] == '\0');
    CHECK(out.substr(0, 2) != frame.substr(0, 2));
  }
  // a unit of its end alone has no bit to flip: it passes
  CHECK(f.pass(LinkFaults::to_host, std::string(1, '\0'), 0) == std::string(1, '\0'));
}
