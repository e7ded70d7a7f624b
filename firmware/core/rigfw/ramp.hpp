#pragma once
// Ramp limiter (thesis 5.1.3): a value moves toward its target by at most a given step per tick.

namespace rigfw {

//! `current` moved toward `target` by at most `max_step` (>= 0).
template <class S>
constexpr S ramp_toward(S current, S target, S max_step) {
  const S d = target - current;
  if (d > max_step) return current + max_step;
  if (d < -max_step) return current - max_step;
  return target;
}

//! `v` clamped to [lo, hi].
template <class S>
constexpr S clamp(S v, S lo, S hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}

} // namespace rigfw
