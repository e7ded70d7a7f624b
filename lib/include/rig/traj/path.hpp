#pragma once
// Planar paths parameterized by true arc length s in [0, length()] (gen-trajectory).
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace rig::traj {

using Vec2 = Eigen::Vector2d;

//! The geometry of a path at one arc length: position, unit tangent, signed curvature
//! (positive turning left) and its derivative along the path.
struct PathPoint {
  Vec2 p_world{0, 0};
  Vec2 tangent{1, 0};
  double curvature_1pm = 0;     //!< d(heading)/ds, 1/m
  double dcurvature_ds_1pm2 = 0; //!< d(curvature)/ds, 1/m^2
};

//! A path in the world frame, parameterized by arc length.
class Path {
 public:
  virtual ~Path() = default;
  //! Total arc length in m (> 0).
  [[nodiscard]] virtual double length() const = 0;
  //! The geometry at arc length s; s is clamped to [0, length()].
  [[nodiscard]] virtual PathPoint at(double s) const = 0;
};

using PathPtr = std::shared_ptr<const Path>;

//! A straight segment from `from` to `to` (distinct points).
PathPtr make_line(const Vec2& from, const Vec2& to);
//! A circular arc about `center`, of `radius` > 0, from polar angle `start_rad`, turning by
//! `sweep_rad` (positive counter-clockwise, nonzero).
PathPtr make_arc(const Vec2& center, double radius, double start_rad, double sweep_rad);
//! The arc from p0 through p1 to p2 (the wheel-legged paper's curve by three points); the
//! points must not be collinear (usage error naming --through otherwise).
PathPtr make_arc_through(const Vec2& p0, const Vec2& p1, const Vec2& p2);
//! Paths joined end to end (each must start where the previous one ends).
PathPtr make_chain(std::vector<PathPtr> pieces);

//! A plane curve r(tau) for tau in [0, tau_end] with its first three derivatives.
class Curve {
 public:
  virtual ~Curve() = default;
  [[nodiscard]] virtual double tau_end() const = 0;
  //! r, r', r'', r''' at tau.
  virtual void eval(double tau, Vec2& r, Vec2& d1, Vec2& d2, Vec2& d3) const = 0;
  //! r' alone (the integrand of the arc length).
  [[nodiscard]] virtual Vec2 velocity(double tau) const = 0;
};

//! A curve re-parameterized by its true arc length (arc_length.cpp), to `rel_tol` relative.
PathPtr make_arc_length_path(std::shared_ptr<const Curve> curve, double rel_tol = 1e-12);

//! The thesis's sine, eq. (4.2.4): x = a1*tau, y = a2*cos(omega*tau) - a2, tau in [0, t_end].
std::shared_ptr<const Curve> make_sine_curve(double a1, double a2, double omega, double t_end);
//! The thesis's parabola: x = a1*tau, y = a2^2*tau^2, tau in [0, t_end].
std::shared_ptr<const Curve> make_parabola_curve(double a1, double a2, double t_end);

} // namespace rig::traj
