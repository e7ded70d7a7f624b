#pragma once
// A continuous angle from an absolute encoder's counts. A reading c in [0, n) of an n-count
// encoder whose angle zero reads c0 is the angle
//   theta = sign 2 pi (c - c0 + n w) / n
// where the turn count w changes by one whenever two successive readings differ by more than
// half a turn (the angle cannot move that far in one period): 16383 -> 0 on a 14-bit AS5048 is a
// step of +1 count, not -16383. The first reading is placed in (-pi, pi].
#include <stdint.h>

namespace rigfw {

//! How an encoder's counts map onto the angle it measures.
struct AbsoluteAngleConfig {
  uint32_t zero_counts = 0; //!< the reading at angle zero (the offset a board keeps in flash)
  bool reversed = false;    //!< the angle grows as the counts fall
};

//! What the unwrapping remembers between readings.
struct AbsoluteAngleState {
  uint32_t last = 0;  //!< the last reading less zero_counts, in [0, n)
  int32_t turns = 0;  //!< w
  bool primed = false;
};

//! Takes a reading `counts` of an encoder of `resolution` counts per turn (> 1); returns theta (rad).
template <class S>
S absolute_angle_update(const AbsoluteAngleConfig& c, AbsoluteAngleState& s, uint32_t counts, uint32_t resolution) {
  const uint32_t n = resolution;
  const uint32_t at = (counts % n + n - c.zero_counts % n) % n;
  const uint32_t half = n / 2;
  if (!s.primed) {
    s.turns = at > half ? -1 : 0;
    s.primed = true;
  } else if (at > s.last && at - s.last > half) {
    --s.turns; // backwards through zero
  } else if (at < s.last && s.last - at > half) {
    ++s.turns; // forwards through zero
  }
  s.last = at;
  const int64_t total = static_cast<int64_t>(s.turns) * static_cast<int64_t>(n) + static_cast<int64_t>(at);
  const S theta = S(6.283185307179586476925) * S(total) / S(n);
  return c.reversed ? -theta : theta;
}

} // namespace rigfw
