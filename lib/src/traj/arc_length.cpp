// Re-parameterizing a curve r(tau) by its true arc length s (the thesis's Appendix A
// maps s linearly onto tau instead, see doc/design.md, the publications' slips):
//   s(tau) = integral_0^tau |r'(u)| du   (adaptive Gauss-Kronrod 7-15 panels)
//   tau(s) by Newton's method on s(tau) - s inside the panel holding s, kept in bracket.
#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "rig/io/error.hpp"
#include "rig/traj/path.hpp"

namespace rig::traj {

namespace {

// Kronrod 15-point nodes (positive half, x[7] = 0) and weights; Gauss 7-point weights on the
// odd-indexed nodes (Piessens et al., QUADPACK qk15)
constexpr std::array<double, 8> xgk = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                       0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                       0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                       0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr std::array<double, 8> wgk = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                       0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                       0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                       0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> wg = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                      0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

// Gauss-Legendre 5-point nodes and weights on [-1, 1]: the rule of partial panels
constexpr std::array<double, 5> xgl = {-0.906179845938663992797626878299393, -0.538469310105683091036314420700208, 0.0,
                                       0.538469310105683091036314420700208, 0.906179845938663992797626878299393};
constexpr std::array<double, 5> wgl = {0.236926885056189087514264040719918, 0.478628670499366468041291514835638,
                                       0.568888888888888888888888888888889, 0.478628670499366468041291514835638,
                                       0.236926885056189087514264040719918};

// the 5-point Gauss-Legendre integral of |r'| over [a, b]
double integrate5(const Curve& c, double a, double b) {
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0;
  for (std::size_t j = 0; j < 5; ++j) sum += wgl[j] * c.velocity(mid + half * xgl[j]).norm();
  return sum * half;
}

struct Rule {
  double kronrod, gauss;
};

// the 15-point Kronrod and embedded 7-point Gauss estimates of the integral of |r'| over [a, b]
Rule integrate(const Curve& c, double a, double b) {
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  const double fc = c.velocity(mid).norm();
  double k = wgk[7] * fc, g = wg[3] * fc;
  for (int j = 0; j < 7; ++j) {
    const double f = c.velocity(mid - half * xgk[j]).norm() + c.velocity(mid + half * xgk[j]).norm();
    k += wgk[j] * f;
    if (j % 2 == 1) g += wg[j / 2] * f;
  }
  return {k * half, g * half};
}

class ArcLengthPath final : public Path {
  static constexpr std::size_t max_panels = std::size_t{1} << 20;

 public:
  ArcLengthPath(std::shared_ptr<const Curve> curve, double rel_tol) : curve_(std::move(curve)) {
    const double end = curve_->tau_end();
    // a first estimate of the length sets the absolute tolerance of every panel
    constexpr int initial = 64; // enough panels that the first guess of tau(s) is close
    double estimate = 0;
    for (int i = 0; i < initial; ++i) estimate += integrate(*curve_, end * i / initial, end * (i + 1) / initial).kronrod;
    if (!std::isfinite(estimate))
      fail_operation("cannot measure the curve: its length overflows a double; expected smaller scales or a shorter --t-end");
    const double tol = rel_tol * estimate;
    // adaptive bisection: a panel is kept when its Kronrod and Gauss estimates agree
    tau_.push_back(0);
    cum_.push_back(0);
    speed_.push_back(curve_->velocity(0).norm());
    for (int i = 0; i < initial; ++i) refine(end * i / initial, end * (i + 1) / initial, tol / initial, 0);
    length_ = cum_.back();
  }

  [[nodiscard]] double length() const override { return length_; }

  [[nodiscard]] PathPoint at(double s) const override {
    const double tau = tau_of(std::clamp(s, 0.0, length_));
    Vec2 r, d1, d2, d3;
    curve_->eval(tau, r, d1, d2, d3);
    // curvature k = (r' x r'')/|r'|^3 and dk/ds = (dk/dtau)/|r'|
    const double sp = d1.norm();
    const double cr = d1.x() * d2.y() - d1.y() * d2.x();
    const double cr3 = d1.x() * d3.y() - d1.y() * d3.x();
    const double dot = d1.dot(d2);
    const double k = cr / (sp * sp * sp);
    const double dk_dtau = (cr3 * sp * sp - 3 * cr * dot) / (sp * sp * sp * sp * sp);
    return {r, d1 / sp, k, dk_dtau / sp};
  }

 private:
  // a panel is kept when the Kronrod rule agrees with both embedded Gauss rules (7-point) and
  // the 5-point Gauss-Legendre rule used later on parts of the panel
  void refine(double a, double b, double tol, int depth) {
    const Rule q = integrate(*curve_, a, b);
    const double gl5 = integrate5(*curve_, a, b);
    if ((std::fabs(q.kronrod - q.gauss) <= tol && std::fabs(q.kronrod - gl5) <= tol) || depth >= 40) {
      tau_.push_back(b);
      cum_.push_back(cum_.back() + q.kronrod);
      speed_.push_back(curve_->velocity(b).norm());
      return;
    }
    // a curve that needs this many panels oscillates faster than any trajectory can follow
    if (tau_.size() + static_cast<std::size_t>(depth) > max_panels)
      fail_operation(fmt::format("cannot measure the curve: it needs more than {} panels for its arc length; expected a "
                                 "smaller --omega, --t-end or scale", max_panels));
    const double m = 0.5 * (a + b);
    refine(a, m, 0.5 * tol, depth + 1);
    refine(m, b, 0.5 * tol, depth + 1);
  }

  // tau with s(tau) = s: Newton's method inside the panel holding s (partial integrals by the
  // 5-point rule), kept in bracket
  [[nodiscard]] double tau_of(double s) const {
    if (s <= 0) return 0;
    if (s >= length_) return tau_.back();
    const auto it = std::upper_bound(cum_.begin(), cum_.end(), s);
    const auto i = static_cast<std::size_t>(it - cum_.begin()) - 1;
    double lo = tau_[i], hi = tau_[i + 1];
    const double h = hi - lo, ds = s - cum_[i];
    // first guess: invert the cubic Hermite model of s on the panel (ends and slopes exact),
    // s(tau_i + u) ~ v0*u + c2*u^2 + c3*u^3, by Newton's method on the cubic
    const double v0 = speed_[i], v1 = speed_[i + 1], S = cum_[i + 1] - cum_[i];
    const double c2 = (3 * S / h - 2 * v0 - v1) / h, c3 = (v0 + v1 - 2 * S / h) / (h * h);
    double u = ds / S * h;
    for (int j = 0; j < 4; ++j) {
      const double slope = v0 + u * (2 * c2 + 3 * c3 * u);
      if (!(slope > 0)) break;
      u -= (u * (v0 + u * (c2 + c3 * u)) - ds) / slope;
    }
    double tau = std::clamp(tau_[i] + u, lo, hi);
    // Newton's error after a step d is about k*d^2, k = |s''|/(2 s') (taken twice, from the panel)
    const double k = std::fabs(v1 - v0) / (h * std::min(v0, v1));
    for (int iter = 0; iter < 30; ++iter) {
      const double g = integrate5(*curve_, tau_[i], tau) - ds;
      if (g > 0) hi = tau;
      else lo = tau;
      double next = tau - g / curve_->velocity(tau).norm();
      if (!(next >= lo && next <= hi)) next = 0.5 * (lo + hi);
      const double step = std::fabs(next - tau);
      tau = next;
      if (k * step * step <= 1e-16 * h || step <= 1e-13 * h) break;
    }
    return tau;
  }

  std::shared_ptr<const Curve> curve_;
  std::vector<double> tau_, cum_, speed_; // panel bounds, arc length and |r'| at each
  double length_ = 0;
};

} // namespace

PathPtr make_arc_length_path(std::shared_ptr<const Curve> curve, double rel_tol) {
  return std::make_shared<ArcLengthPath>(std::move(curve), rel_tol);
}

} // namespace rig::traj
