#include "rig/sim/run_timeline.hpp"

#include <cmath>

#include <fmt/format.h>

#include "rig/io/flag_checks.hpp"

namespace rig::sim {

namespace {

// the board's millisecond clock at tick k, as the host sets it
std::int64_t clock_ms(const RunTimeline& tl, std::int64_t k) { return std::llround(tl.time_s(k) * 1000.0); }

} // namespace

std::int64_t first_tick_at(double t_s, double period_s) {
  return static_cast<std::int64_t>(std::ceil(t_s / period_s - reference_time_tolerance_s / period_s));
}

RunTimeline plan_run(const AirsatModel& m, const Scenario& sc, const Reference& ref, double max_time_s) {
  RunTimeline tl;
  tl.period_s = m.control_period_s;
  // bound the run in seconds first, so a hold of 1e300 s never becomes a tick count
  const double rough_s = sc.start_s + m.countdown_s + ref.duration_s() + 2 * tl.period_s + sc.hold_s;
  const auto too_long = [&](double s) {
    fail_data(fmt::format("the run would simulate {} s (start {} s, countdown {} s, reference {} s, scenario hold_s {} s), "
                          "more than --max-time {} s: raise --max-time to run it",
                          io::number_for_message(s), io::number_for_message(sc.start_s), io::number_for_message(m.countdown_s),
                          io::number_for_message(ref.duration_s()), io::number_for_message(sc.hold_s), io::number_for_message(max_time_s)));
  };
  if (!(rough_s <= max_time_s + 2 * tl.period_s)) too_long(rough_s);
  // and in ticks an integer holds exactly (2^53), whatever the bound
  if (!(rough_s / tl.period_s < 9e15)) fail_data(fmt::format("the run would simulate {} s: more control ticks than can be counted", io::number_for_message(rough_s)));

  // start line, then the board's countdown on its millisecond clock (board_state.hpp)
  tl.start_tick = first_tick_at(sc.start_s, tl.period_s);
  const std::int64_t countdown_ms = std::llround(m.countdown_s * 1000.0);
  tl.running_tick = tl.start_tick + std::max<std::int64_t>(0, first_tick_at(m.countdown_s, tl.period_s) - 1);
  while (clock_ms(tl, tl.running_tick) - clock_ms(tl, tl.start_tick) < countdown_ms) ++tl.running_tick;
  // samples k = 0 .. reference_ticks - 1; at the next tick the board finds the reference done
  // (COMPLETE), a tick later it is back in IDLE, and the scenario's hold_s follows
  tl.reference_ticks = ref.ticks(tl.period_s);
  tl.end_tick = tl.running_tick + tl.reference_ticks + 1 + std::max<std::int64_t>(0, first_tick_at(sc.hold_s, tl.period_s));
  if (tl.time_s(tl.end_tick) > max_time_s) too_long(tl.time_s(tl.end_tick));
  return tl;
}

} // namespace rig::sim
