// The thesis's example curves (section 4.2.4, Appendix A lines 53-64), as r(tau) with derivatives.
#include <cmath>

#include <fmt/format.h>

#include "rig/io/error.hpp"
#include "rig/traj/path.hpp"

namespace rig::traj {

namespace {

// x = a1*tau, y = a2*cos(omega*tau) - a2   (eq. 4.2.4 with x/a1 = tau)
class Sine final : public Curve {
 public:
  Sine(double a1, double a2, double omega, double t_end) : a1_(a1), a2_(a2), w_(omega), end_(t_end) {}
  [[nodiscard]] double tau_end() const override { return end_; }
  void eval(double tau, Vec2& r, Vec2& d1, Vec2& d2, Vec2& d3) const override {
    const double c = std::cos(w_ * tau), s = std::sin(w_ * tau);
    r = {a1_ * tau, a2_ * c - a2_};
    d1 = {a1_, -a2_ * w_ * s};
    d2 = {0, -a2_ * w_ * w_ * c};
    d3 = {0, a2_ * w_ * w_ * w_ * s};
  }
  [[nodiscard]] Vec2 velocity(double tau) const override { return {a1_, -a2_ * w_ * std::sin(w_ * tau)}; }

 private:
  double a1_, a2_, w_, end_;
};

// x = a1*tau, y = a2^2*tau^2
class Parabola final : public Curve {
 public:
  Parabola(double a1, double a2, double t_end) : a1_(a1), k_(a2 * a2), end_(t_end) {}
  [[nodiscard]] double tau_end() const override { return end_; }
  void eval(double tau, Vec2& r, Vec2& d1, Vec2& d2, Vec2& d3) const override {
    r = {a1_ * tau, k_ * tau * tau};
    d1 = {a1_, 2 * k_ * tau};
    d2 = {0, 2 * k_};
    d3 = {0, 0};
  }
  [[nodiscard]] Vec2 velocity(double tau) const override { return {a1_, 2 * k_ * tau}; }

 private:
  double a1_, k_, end_;
};

void check_common(double a1, double t_end) {
  if (!(a1 != 0) || !std::isfinite(a1)) fail_usage(fmt::format("--a1 {} is not a nonzero number; expected the x scale in m per unit of tau", a1));
  if (!(t_end > 0) || !std::isfinite(t_end)) fail_usage(fmt::format("--t-end {} is not positive; expected the end of tau > 0", t_end));
}

} // namespace

std::shared_ptr<const Curve> make_sine_curve(double a1, double a2, double omega, double t_end) {
  check_common(a1, t_end);
  if (!std::isfinite(a2)) fail_usage(fmt::format("--a2 {} is not a finite number", a2));
  if (!std::isfinite(omega)) fail_usage(fmt::format("--omega {} is not a finite number", omega));
  return std::make_shared<Sine>(a1, a2, omega, t_end);
}

std::shared_ptr<const Curve> make_parabola_curve(double a1, double a2, double t_end) {
  check_common(a1, t_end);
  if (!std::isfinite(a2)) fail_usage(fmt::format("--a2 {} is not a finite number", a2));
  return std::make_shared<Parabola>(a1, a2, t_end);
}

} // namespace rig::traj
