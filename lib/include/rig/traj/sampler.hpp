#pragma once
// A trajectory plan (moves along paths, turns in place, holds) and its sampling at a period.
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "rig/traj/heading.hpp"
#include "rig/traj/path.hpp"
#include "rig/traj/profile.hpp"

namespace rig::traj {

//! The output columns, in order: world frame, SI.
inline constexpr std::array<std::string_view, 11> sample_columns = {"t", "s", "x", "y", "theta", "vx", "vy",
                                                                    "omega", "ax", "ay", "alpha"};

//! One sample of a trajectory; s is the arc length travelled from the start.
struct Sample {
  double t = 0, s = 0, x = 0, y = 0, theta = 0, vx = 0, vy = 0, omega = 0, ax = 0, ay = 0, alpha = 0;
  [[nodiscard]] std::array<double, 11> values() const { return {t, s, x, y, theta, vx, vy, omega, ax, ay, alpha}; }
};

//! One motion: along `path` with `profile` (of its length), or, when path is null, a turn in
//! place at `position` from `theta_start_rad` by `direction` * profile distance.
struct Move {
  PathPtr path;
  Profile profile;
  Vec2 position{0, 0};
  double theta_start_rad = 0;
  double direction = 1;
};

//! Everything needed to sample a trajectory.
struct Plan {
  std::vector<Move> moves;  //!< run one after the other
  HeadingSpec heading;      //!< theta along paths
  Vec2 start_position{0, 0}; //!< pose when there are no moves (hold)
  double start_theta_rad = 0;
  double period_s = 0.1;    //!< > 0
  double duration_s = 0;    //!< total time; the end pose is held up to it (0: motion time)
  std::vector<std::string> comments; //!< comment lines of the input (waypoints), carried through
};

//! Streams the samples of a plan: t = k * period for k = 0, 1, ... up to the end of the
//! motion (the last sample at or after it, so the end pose is always sampled), the heading's
//! settling, and duration_s. A motion that ends moving (v_end > 0) is not held: its last
//! sample is at the end of the motion exactly.
class Sampler {
 public:
  explicit Sampler(const Plan& plan);
  //! The next sample; false after the last.
  bool next(Sample& out);
  //! Motion time of the moves, s (without holding).
  [[nodiscard]] double motion_time_s() const noexcept { return motion_end_; }

 private:
  Sample evaluate(double t);
  [[nodiscard]] double time_of(std::size_t k) const;
  const Plan& plan_;
  std::vector<double> move_start_; // start time of each move
  std::vector<double> s_start_;    // arc length travelled before each move
  double motion_end_ = 0;
  bool moving_end_ = false; // the last move arrives at --v-end > 0: no hold, last sample at its end
  std::size_t k_ = 0, move_ = 0;
  bool done_ = false;
  double last_theta_ = 0;
  double t_prev_ = 0;
  HeadingLimiter limiter_;
};

//! Samples a whole plan into memory.
std::vector<Sample> sample_all(const Plan& plan);

//! Passes vx, vy and omega through a zero-phase 2nd-order Butterworth low-pass of `cutoff_hz`
//! at the sample rate 1/period_s (Octave's butter + filtfilt), then sets ax, ay and alpha to
//! their derivatives (central differences).
void filter_velocities(std::vector<Sample>& samples, double cutoff_hz, double period_s);

} // namespace rig::traj
