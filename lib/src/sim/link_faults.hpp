#pragma once
// sim-run --serve --link-faults drop=P,flip=P,delay=S[,seed=N][,way=both|in|out]: faults on the
// emulated board's host link, seeded, in both directions or one (in: to the board; out: to the host). The bytes are judged a unit at a time, a unit being what ends
// with a frame's 0x00 on a binary link or a newline on a text one (a unit is held until its end
// has come): each is
// lost with probability `drop`, has one random bit flipped with probability `flip` (not in the
// byte that ends it), and arrives `delay` seconds of emulated time late.
#include <cstdint>
#include <deque>
#include <random>
#include <string>
#include <string_view>
#include <utility>

namespace rig::sim {

struct LinkFaultSpec {
  double drop = 0, flip = 0, delay_s = 0;
  std::uint64_t seed = 1;
  bool to_board = true, to_host = true; //!< the ways that have the faults
  char unit_end = '\0'; //!< what ends a unit: a frame's 0x00 (the binary link), or '\n' (Airsat's text lines)
  [[nodiscard]] bool any() const { return drop > 0 || flip > 0 || delay_s > 0; }
};

//! Parses "drop=P,flip=P,delay=S,seed=N,way=W" (any of them, in any order); a usage error otherwise.
LinkFaultSpec parse_link_faults(const std::string& text);

class LinkFaults {
 public:
  enum Direction { to_board = 0, to_host = 1 };
  explicit LinkFaults(const LinkFaultSpec& spec) : spec_(spec), rng_(spec.seed) {}

  //! `bytes` going `d` at emulated time `t_s` through the faults; returns what arrives by then.
  std::string pass(Direction d, std::string_view bytes, double t_s);
  //! Units held for their delay, in either direction.
  [[nodiscard]] bool holding() const { return !way_[0].held.empty() || !way_[1].held.empty(); }
  [[nodiscard]] std::uint64_t dropped() const { return dropped_; }
  [[nodiscard]] std::uint64_t flipped() const { return flipped_; }

 private:
  struct Way {
    std::string partial;                         // a unit whose end has not come
    std::deque<std::pair<double, std::string>> held; // (due, unit)
  };
  LinkFaultSpec spec_;
  std::mt19937_64 rng_;
  Way way_[2];
  std::uint64_t dropped_ = 0, flipped_ = 0;
};

} // namespace rig::sim
