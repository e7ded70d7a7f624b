#pragma once
// Heading along a path: tangent to the motion or fixed, with rate/acceleration limits.
#include <limits>
#include <string>

namespace rig::traj {

//! How theta is chosen while moving along a path.
struct HeadingSpec {
  enum class Mode { tangent, fixed };
  Mode mode = Mode::tangent;
  double fixed_rad = 0; //!< theta for Mode::fixed
  double omega_max = std::numeric_limits<double>::infinity(); //!< rad/s, limit on |omega|
  double alpha_max = std::numeric_limits<double>::infinity(); //!< rad/s^2, limit on |alpha|
  [[nodiscard]] bool limited() const noexcept {
    return omega_max < std::numeric_limits<double>::infinity() || alpha_max < std::numeric_limits<double>::infinity();
  }
};

//! The heading as gen-trajectory's --heading says it: "tangent" or "fixed:RAD".
std::string heading_text(const HeadingSpec& heading);

//! The angle b + 2*pi*k nearest to `near` (keeps theta continuous).
double unwrap_near(double angle_rad, double near_rad);

//! Makes theta follow a target heading without exceeding omega_max and alpha_max: a discrete
//! second-order limiter (brake-in-time velocity, then rate and acceleration clamps), so the
//! limits hold at every sample by construction and a still target is reached exactly.
class HeadingLimiter {
 public:
  HeadingLimiter(double omega_max, double alpha_max);
  //! Starts at theta with rate omega (omega is clamped to omega_max).
  void reset(double theta_rad, double omega_radps);
  //! Advances by dt_s toward the target heading and rate at the new time.
  void step(double target_rad, double target_omega_radps, double dt_s);
  [[nodiscard]] double theta() const noexcept { return theta_; }
  [[nodiscard]] double omega() const noexcept { return omega_; }
  [[nodiscard]] double alpha() const noexcept { return alpha_; }
  //! True when theta equals the target and omega its rate (to 1e-12).
  [[nodiscard]] bool settled(double target_rad, double target_omega_radps) const noexcept;

 private:
  double omega_max_, alpha_max_;
  double theta_ = 0, omega_ = 0, alpha_ = 0;
};

} // namespace rig::traj
