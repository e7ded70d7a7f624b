#pragma once
// A run's time line in whole control ticks: every time is k * period for an integer k, never a
// running sum, so equivalent inputs end alike and the reference's last row is commanded.
#include <cstdint>

#include "rig/sim/airsat_model.hpp"
#include "rig/sim/reference.hpp"
#include "rig/sim/scenario.hpp"

namespace rig::sim {

struct RunTimeline {
  double period_s = 0;              //!< the board's control period
  std::int64_t start_tick = 0;      //!< the "start" line is sent (scenario start_s)
  std::int64_t running_tick = 0;    //!< the countdown is over: RUNNING, reference sample 0
  std::int64_t reference_ticks = 0; //!< samples commanded, the last at running_tick + reference_ticks - 1
  std::int64_t end_tick = 0;        //!< the last tick: back in IDLE after the reference (COMPLETE), plus hold_s
  //! Time of tick k: k * period.
  [[nodiscard]] double time_s(std::int64_t k) const { return static_cast<double>(k) * period_s; }
};

//! The first tick at or after `t_s` (a tick within a rounding error of t_s is at it).
std::int64_t first_tick_at(double t_s, double period_s);

//! The time line of a run; a data error (65) when it would simulate more than `max_time_s`,
//! naming what makes it long and the flag that allows it.
RunTimeline plan_run(const AirsatModel& m, const Scenario& sc, const Reference& ref, double max_time_s);

} // namespace rig::sim
