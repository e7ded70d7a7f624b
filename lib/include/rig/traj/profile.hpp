#pragma once
// Motion profiles along a path: s(t), v(t), a(t) as pieces of constant jerk (gen-trajectory's timing flags).
#include <vector>

namespace rig::traj {

//! Limits and boundary speeds of a move of length `distance` (m along a path, or rad of a turn).
struct ProfileLimits {
  double v_max = 0;   //!< > 0
  double a_max = 0;   //!< > 0
  double j_max = 0;   //!< > 0 for an S-curve (jerk-limited), 0 for a trapezoid
  double v_start = 0; //!< in [0, v_max]
  double v_end = 0;   //!< in [0, v_max]
};

//! One piece of a profile: from time t0_s for duration_s with constant jerk, starting at s0, v0, a0.
struct ProfilePiece {
  double t0_s = 0, duration_s = 0;
  double s0 = 0, v0 = 0, a0 = 0, jerk = 0;
};

//! The state of a profile at one time.
struct ProfileState {
  double s = 0, v = 0, a = 0, jerk = 0;
};

//! A rest-to-rest (or v_start-to-v_end) profile covering `distance()` in `duration_s()`.
class Profile {
 public:
  Profile() = default;
  Profile(std::vector<ProfilePiece> pieces, double distance, double v_end);
  //! Time from start to end of the motion, s.
  [[nodiscard]] double duration_s() const noexcept { return duration_s_; }
  [[nodiscard]] double distance() const noexcept { return distance_; }
  [[nodiscard]] double v_end() const noexcept { return v_end_; }
  [[nodiscard]] const std::vector<ProfilePiece>& pieces() const noexcept { return pieces_; }
  //! The state at time t (clamped: before 0 the start, after duration_s() the end at rest or v_end).
  [[nodiscard]] ProfileState at(double t_s) const;

 private:
  std::vector<ProfilePiece> pieces_;
  double distance_ = 0, duration_s_ = 0, v_end_ = 0;
};

//! Trapezoidal speed profile, falling back to a triangle when the distance is too short to
//! reach v_max (the thesis's Trajectory_form, Appendix A.2, with start and end speeds).
//! Infeasible boundary speeds are a usage error naming --v-start/--v-end.
Profile plan_trapezoid(double distance, const ProfileLimits& limits);

//! Jerk-limited (S-curve) profile: acceleration ramps at j_max, |a| <= a_max, |v| <= v_max.
Profile plan_s_curve(double distance, const ProfileLimits& limits);

//! plan_s_curve when j_max > 0, else plan_trapezoid; checks the limits first.
Profile plan_profile(double distance, const ProfileLimits& limits);

} // namespace rig::traj
