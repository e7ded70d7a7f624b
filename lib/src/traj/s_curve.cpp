// Jerk-limited (S-curve) profile along a path: a speed change v_a -> v_b with zero acceleration
// at both ends ramps the acceleration at +-j_max up to a peak <= a_max (seven pieces in all,
// as in the double-S profile of Biagiotti & Melchiorri, ch. 3.4):
//   if dv*j >= a^2:  Tj = a/j,  T = dv/a + Tj   (a plateau at a_max)
//   else:            Tj = sqrt(dv/j), T = 2*Tj  (peak j*Tj < a_max)
// and since the acceleration is symmetric in time the distance is (v_a + v_b)/2 * T. The peak
// speed vp is v_max if the distance allows, else the root of D(vp) = L (D is increasing).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "rig/io/error.hpp"
#include "piece_builder.hpp"

namespace rig::traj {

namespace {

struct Change {
  double tj = 0, total = 0, peak = 0; // jerk time, duration, peak |acceleration|
};

Change speed_change(double dv, double a, double j) {
  if (!(dv > 0)) return {};
  if (dv * j >= a * a) return {a / j, dv / a + a / j, a};
  const double tj = std::sqrt(dv / j);
  return {tj, 2 * tj, j * tj};
}

// distance of accelerating v0 -> vp and decelerating vp -> v1
double distance_via(double vp, const ProfileLimits& l) {
  const Change up = speed_change(vp - l.v_start, l.a_max, l.j_max);
  const Change down = speed_change(vp - l.v_end, l.a_max, l.j_max);
  return 0.5 * (l.v_start + vp) * up.total + 0.5 * (vp + l.v_end) * down.total;
}

// the pieces of one speed change; sign +1 speeds up, -1 slows down
void add_change(detail::PieceBuilder& b, const Change& c, double sign, double j) {
  b.add(c.tj, 0, sign * j);
  b.add(c.total - 2 * c.tj, sign * c.peak, 0);
  b.add(c.tj, sign * c.peak, -sign * j);
}

} // namespace

Profile plan_s_curve(double distance, const ProfileLimits& l) {
  detail::check_limits(distance, l);
  if (!(l.j_max > 0)) fail_usage(fmt::format("--jmax {} is not positive; expected the largest jerk > 0", l.j_max));
  // the shortest motion joining the boundary speeds goes straight from one to the other
  const double v_low = std::max(l.v_start, l.v_end);
  if (distance_via(v_low, l) > distance * (1 + 1e-12))
    fail_usage(fmt::format("--v-start {} and --v-end {} cannot be joined within {} at --amax {} and --jmax {}", l.v_start, l.v_end,
                           distance, l.a_max, l.j_max));
  // peak speed: v_max, or found by bisection so the motion covers the distance exactly
  double vp = l.v_max;
  if (distance_via(l.v_max, l) > distance) {
    double lo = v_low, hi = l.v_max;
    for (int i = 0; i < 200 && hi - lo > 1e-16 * hi; ++i) {
      const double mid = 0.5 * (lo + hi);
      (distance_via(mid, l) <= distance ? lo : hi) = mid;
    }
    vp = lo;
  }
  const Change up = speed_change(vp - l.v_start, l.a_max, l.j_max);
  const Change down = speed_change(vp - l.v_end, l.a_max, l.j_max);
  const double cruise = std::max(0.0, (distance - distance_via(vp, l)) / vp);
  detail::PieceBuilder b(l.v_start);
  add_change(b, up, +1, l.j_max);
  b.add(cruise, 0, 0);
  add_change(b, down, -1, l.j_max);
  return b.finish(distance, l.v_end);
}

} // namespace rig::traj
