#pragma once
// Internal: appends constant-jerk pieces to a profile, carrying s, v, a from one to the next.
#include <vector>

#include "rig/traj/profile.hpp"

namespace rig::traj::detail {

class PieceBuilder {
 public:
  PieceBuilder(double v0) : v_(v0) {}
  //! A piece of `duration` starting with acceleration `a0` and constant `jerk`.
  void add(double duration, double a0, double jerk) {
    if (!(duration > 0)) return;
    pieces_.push_back({t_, duration, s_, v_, a0, jerk});
    const double u = duration;
    s_ += u * (v_ + u * (a0 / 2 + u * jerk / 6));
    v_ += u * (a0 + u * jerk / 2);
    t_ += u;
  }
  [[nodiscard]] double v() const { return v_; }
  Profile finish(double distance, double v_end) { return Profile(std::move(pieces_), distance, v_end); }

 private:
  std::vector<ProfilePiece> pieces_;
  double t_ = 0, s_ = 0, v_;
};

//! Checks limits and boundary speeds (usage errors naming the flags).
void check_limits(double distance, const ProfileLimits& limits);

} // namespace rig::traj::detail
