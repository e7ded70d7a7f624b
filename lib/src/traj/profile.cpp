// Evaluating a profile made of constant-jerk pieces:
//   s = s0 + v0*u + a0*u^2/2 + j*u^3/6,  v = v0 + a0*u + j*u^2/2,  a = a0 + j*u,  u = t - t0.
#include <algorithm>

#include "rig/traj/profile.hpp"

namespace rig::traj {

Profile::Profile(std::vector<ProfilePiece> pieces, double distance, double v_end)
    : pieces_(std::move(pieces)), distance_(distance), v_end_(v_end) {
  // drop empty pieces so a lookup never lands on one
  std::erase_if(pieces_, [](const ProfilePiece& p) { return !(p.duration_s > 0); });
  duration_s_ = pieces_.empty() ? 0.0 : pieces_.back().t0_s + pieces_.back().duration_s;
}

ProfileState Profile::at(double t_s) const {
  if (pieces_.empty()) return {0.0, v_end_, 0.0, 0.0};
  // at the start: the first piece's state (already accelerating in a trapezoid)
  if (t_s <= 0) return {0.0, pieces_.front().v0, pieces_.front().a0, pieces_.front().jerk};
  // at and after the end: exactly the distance, at the end speed (still accelerating as it
  // arrives when the end speed is not zero)
  if (t_s >= duration_s_) {
    const ProfilePiece& last = pieces_.back();
    return {distance_, v_end_, v_end_ > 0 ? last.a0 + last.jerk * last.duration_s : 0.0, 0.0};
  }
  const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t_s, [](double t, const ProfilePiece& p) { return t < p.t0_s; });
  const ProfilePiece& p = *(it - 1);
  const double u = t_s - p.t0_s;
  const double s = p.s0 + u * (p.v0 + u * (p.a0 / 2 + u * p.jerk / 6));
  const double v = p.v0 + u * (p.a0 + u * p.jerk / 2);
  return {std::clamp(s, 0.0, distance_), std::max(v, 0.0), p.a0 + p.jerk * u, p.jerk};
}

} // namespace rig::traj
