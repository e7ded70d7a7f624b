// The loop's clock: the physics step must divide the tick, so every tick falls on a step.
#include "rig/sim/loop.hpp"

#include <cmath>

namespace rig::sim {

LoopClock loop_clock(double period_s, double dt_s, const char* period_name) {
  // at most 1e9 steps a tick, so the count stays exact in an integer
  if (!(dt_s > 0) || !(period_s / dt_s < 1e9 + 0.5))
    fail_usage(fmt::format("--dt {} s must divide {} {} s (at most 1e9 steps a period)", dt_s, period_name, period_s));
  const auto steps = static_cast<std::int64_t>(std::llround(period_s / dt_s));
  if (steps < 1 || std::abs(static_cast<double>(steps) * dt_s - period_s) > 1e-9 * period_s)
    fail_usage(fmt::format("--dt {} s must divide {} {} s", dt_s, period_name, period_s));
  return LoopClock{period_s, steps};
}

} // namespace rig::sim
