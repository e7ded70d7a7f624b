// Straight lines and circular arcs, parameterized by arc length in closed form.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "rig/io/error.hpp"
#include "rig/traj/path.hpp"

namespace rig::traj {

namespace {

class Line final : public Path {
 public:
  Line(const Vec2& from, const Vec2& to) : from_(from), to_(to), length_((to - from).norm()), dir_((to - from) / length_) {}
  [[nodiscard]] double length() const override { return length_; }
  [[nodiscard]] PathPoint at(double s) const override {
    s = std::clamp(s, 0.0, length_);
    // the end is returned exactly, not as from + L*dir
    const Vec2 p = s >= length_ ? to_ : Vec2(from_ + s * dir_);
    return {p, dir_, 0.0, 0.0};
  }

 private:
  Vec2 from_, to_;
  double length_;
  Vec2 dir_;
};

class Arc final : public Path {
 public:
  Arc(const Vec2& center, double radius, double start, double sweep)
      : center_(center), radius_(radius), start_(start), sign_(sweep > 0 ? 1.0 : -1.0), length_(radius * std::fabs(sweep)) {}
  [[nodiscard]] double length() const override { return length_; }
  [[nodiscard]] PathPoint at(double s) const override {
    s = std::clamp(s, 0.0, length_);
    // polar angle of the point; the tangent is the radius turned by 90 degrees toward the sweep
    const double phi = start_ + sign_ * s / radius_;
    const double c = std::cos(phi), sn = std::sin(phi);
    return {center_ + radius_ * Vec2(c, sn), sign_ * Vec2(-sn, c), sign_ / radius_, 0.0};
  }

 private:
  Vec2 center_;
  double radius_, start_, sign_, length_;
};

class Chain final : public Path {
 public:
  explicit Chain(std::vector<PathPtr> pieces) : pieces_(std::move(pieces)) {
    double s = 0;
    for (const auto& p : pieces_) {
      starts_.push_back(s);
      s += p->length();
    }
    length_ = s;
  }
  [[nodiscard]] double length() const override { return length_; }
  [[nodiscard]] PathPoint at(double s) const override {
    s = std::clamp(s, 0.0, length_);
    // the last piece that starts at or before s
    const auto it = std::upper_bound(starts_.begin(), starts_.end(), s);
    const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - starts_.begin()) - 1));
    return pieces_[i]->at(s - starts_[i]);
  }

 private:
  std::vector<PathPtr> pieces_;
  std::vector<double> starts_;
  double length_ = 0;
};

} // namespace

PathPtr make_line(const Vec2& from, const Vec2& to) {
  if (!((to - from).norm() > 0))
    fail_usage(fmt::format("--from {},{} and --to {},{} are the same point; expected two distinct points", from.x(), from.y(),
                           to.x(), to.y()));
  return std::make_shared<Line>(from, to);
}

PathPtr make_arc(const Vec2& center, double radius, double start_rad, double sweep_rad) {
  if (!(radius > 0) || !std::isfinite(radius)) fail_usage(fmt::format("--radius {} is not a positive length; expected R > 0 in m", radius));
  if (!(sweep_rad != 0) || !std::isfinite(sweep_rad))
    fail_usage(fmt::format("--sweep {} is not a nonzero angle; expected the turn in rad (positive counter-clockwise)", sweep_rad));
  if (!std::isfinite(start_rad)) fail_usage(fmt::format("--start {} is not a finite angle in rad", start_rad));
  return std::make_shared<Arc>(center, radius, start_rad, sweep_rad);
}

// circle through three points: the center solves |c-p0| = |c-p1| = |c-p2|
PathPtr make_arc_through(const Vec2& p0, const Vec2& p1, const Vec2& p2) {
  const Vec2 u = p1 - p0, w = p2 - p0;
  const double cross = u.x() * w.y() - u.y() * w.x();
  const double scale = std::max({u.squaredNorm(), w.squaredNorm(), (p2 - p1).squaredNorm()});
  if (!(std::fabs(cross) > 1e-12 * scale))
    fail_usage(fmt::format("--through {},{} {},{} {},{}: the three points are collinear (or repeated); "
                           "expected three points of a circle",
                           p0.x(), p0.y(), p1.x(), p1.y(), p2.x(), p2.y()));
  const double d = 2 * cross;
  const Vec2 c_rel((w.y() * u.squaredNorm() - u.y() * w.squaredNorm()) / d, (u.x() * w.squaredNorm() - w.x() * u.squaredNorm()) / d);
  const Vec2 center = p0 + c_rel;
  const double radius = c_rel.norm();
  // p0 -> p1 -> p2 turns counter-clockwise around the circle when the triangle does (cross > 0)
  const double a0 = std::atan2(p0.y() - center.y(), p0.x() - center.x());
  const double a2 = std::atan2(p2.y() - center.y(), p2.x() - center.x());
  double sweep = a2 - a0;
  if (cross > 0) {
    while (sweep <= 0) sweep += 2 * M_PI;
  } else {
    while (sweep >= 0) sweep -= 2 * M_PI;
  }
  return std::make_shared<Arc>(center, radius, a0, sweep);
}

PathPtr make_chain(std::vector<PathPtr> pieces) {
  if (pieces.size() == 1) return pieces.front();
  return std::make_shared<Chain>(std::move(pieces));
}

} // namespace rig::traj
