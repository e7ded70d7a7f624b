// Trapezoidal speed profile with a triangular fallback (the thesis's Trajectory_form, Appendix
// A.2, generalized to start and end speeds v0, v1):
//   peak vp = min(v_max, sqrt(a*L + (v0^2 + v1^2)/2)),
//   accelerate (vp - v0)/a, cruise (L - d_acc - d_dec)/vp, decelerate (vp - v1)/a.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "rig/io/error.hpp"
#include "piece_builder.hpp"

namespace rig::traj {

namespace detail {

void check_limits(double distance, const ProfileLimits& l) {
  if (!(l.v_max > 0) || !std::isfinite(l.v_max)) fail_usage(fmt::format("--vmax {} is not positive; expected the top speed > 0", l.v_max));
  if (!(l.a_max > 0) || !std::isfinite(l.a_max))
    fail_usage(fmt::format("--amax {} is not positive; expected the largest acceleration > 0", l.a_max));
  if (!(l.j_max >= 0) || !std::isfinite(l.j_max))
    fail_usage(fmt::format("--jmax {} is not positive; expected the largest jerk > 0", l.j_max));
  if (!(l.v_start >= 0 && l.v_start <= l.v_max))
    fail_usage(fmt::format("--v-start {} is not in [0, --vmax {}]", l.v_start, l.v_max));
  if (!(l.v_end >= 0 && l.v_end <= l.v_max)) fail_usage(fmt::format("--v-end {} is not in [0, --vmax {}]", l.v_end, l.v_max));
  if (!(distance > 0) || !std::isfinite(distance))
    fail_usage(fmt::format("the move's length {} m is not a finite length > 0; expected points a finite distance apart", distance));
}

} // namespace detail

Profile plan_trapezoid(double distance, const ProfileLimits& l) {
  detail::check_limits(distance, l);
  const double a = l.a_max, v0 = l.v_start, v1 = l.v_end;
  // the boundary speeds must be joinable within the distance
  if (std::fabs(v1 * v1 - v0 * v0) > 2 * a * distance * (1 + 1e-12))
    fail_usage(fmt::format("--v-start {} and --v-end {} cannot be joined within {} at --amax {}; "
                           "expected |v_end^2 - v_start^2| <= 2*amax*length",
                           v0, v1, distance, a));
  const double vp = std::min(l.v_max, std::sqrt(a * distance + 0.5 * (v0 * v0 + v1 * v1)));
  const double t_acc = std::max(0.0, (vp - v0) / a), t_dec = std::max(0.0, (vp - v1) / a);
  const double d_acc = 0.5 * (v0 + vp) * t_acc, d_dec = 0.5 * (vp + v1) * t_dec;
  // a triangle has no cruise (not even a rounding error's worth)
  const double t_cruise = vp < l.v_max ? 0.0 : std::max(0.0, (distance - d_acc - d_dec) / vp);
  detail::PieceBuilder b(v0);
  b.add(t_acc, a, 0);
  b.add(t_cruise, 0, 0);
  b.add(t_dec, -a, 0);
  return b.finish(distance, v1);
}

Profile plan_profile(double distance, const ProfileLimits& limits) {
  return limits.j_max > 0 ? plan_s_curve(distance, limits) : plan_trapezoid(distance, limits);
}

} // namespace rig::traj
