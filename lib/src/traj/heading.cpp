// Heading: tangent or fixed, and a limiter that keeps |omega| <= omega_max and |alpha| <= alpha_max
// (the thesis limits the tangent heading afterwards, Appendix A lines 136-149).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "rig/traj/heading.hpp"

namespace rig::traj {

std::string heading_text(const HeadingSpec& heading) {
  return heading.mode == HeadingSpec::Mode::tangent ? std::string("tangent") : fmt::format("fixed:{}", heading.fixed_rad);
}

double unwrap_near(double angle_rad, double near_rad) {
  return angle_rad + 2 * M_PI * std::round((near_rad - angle_rad) / (2 * M_PI));
}

HeadingLimiter::HeadingLimiter(double omega_max, double alpha_max) : omega_max_(omega_max), alpha_max_(alpha_max) {}

void HeadingLimiter::reset(double theta_rad, double omega_radps) {
  theta_ = theta_rad;
  omega_ = std::clamp(omega_radps, -omega_max_, omega_max_);
  alpha_ = 0;
}

namespace {

// the largest speed w >= 0 from which braking by u = alpha*dt per step (w, w-u, w-2u, ...
// while positive, each held for dt) covers at most the error e: with m steps,
// e = dt*(m*w - u*m*(m-1)/2) for w in ((m-1)u, m*u]
double brake_speed(double e, double alpha, double dt) {
  if (!(e > 0)) return 0;
  if (!std::isfinite(alpha)) return e / dt;
  const double u = alpha * dt;
  const double estimate = std::sqrt(u * u / 4 + 2 * alpha * e) - u / 2;
  double m = std::max(1.0, std::ceil(estimate / u));
  for (int iter = 0; iter < 8; ++iter) {
    const double w = (e / dt + u * m * (m - 1) / 2) / m;
    if (w > m * u) m += 1;
    else if (w <= (m - 1) * u && m > 1) m -= 1;
    else return w;
  }
  return estimate;
}

} // namespace

// one step toward the target at the new time: the error left after the target's own motion is
// closed at the speed that can still brake in time, then the rate and acceleration clamps
void HeadingLimiter::step(double target_rad, double target_omega_radps, double dt_s) {
  const double e = target_rad - theta_ - target_omega_radps * dt_s;
  double want = target_omega_radps + std::copysign(brake_speed(std::fabs(e), alpha_max_, dt_s), e);
  want = std::clamp(want, -omega_max_, omega_max_);
  const double ad = alpha_max_ * dt_s;
  const double next = std::isfinite(alpha_max_) ? std::clamp(want, omega_ - ad, omega_ + ad) : want;
  alpha_ = (next - omega_) / dt_s;
  omega_ = next;
  theta_ += omega_ * dt_s;
}

bool HeadingLimiter::settled(double target_rad, double target_omega_radps) const noexcept {
  return std::fabs(target_rad - theta_) <= 1e-12 * std::max(1.0, std::fabs(target_rad)) && std::fabs(omega_ - target_omega_radps) <= 1e-12;
}

} // namespace rig::traj
