// Polylines through waypoints; a corner turning by phi is cut back by d = r*tan(|phi|/2) on both
// legs and replaced by the arc of radius r tangent to both, so the path is tangent-continuous.
#include <cmath>

#include <fmt/format.h>

#include "rig/io/csv.hpp"
#include "rig/traj/polyline.hpp"

namespace rig::traj {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

std::string point_text(const Vec2& p) { return fmt::format("({}, {})", p.x(), p.y()); }

} // namespace

std::vector<PathPtr> make_polyline(const std::vector<Waypoint>& pts, double r) {
  if (pts.size() < 2)
    fail_data(fmt::format("a polyline needs at least two waypoints; got {}", pts.size()), pts.empty() ? Where{} : pts.front().where);
  if (!(r >= 0) || !std::isfinite(r)) fail_usage(fmt::format("--radius {} is not a length >= 0 in m", r));
  const std::size_t n = pts.size();
  for (std::size_t i = 1; i < n; ++i)
    if (!((pts[i].p_world - pts[i - 1].p_world).norm() > 0))
      fail_data(fmt::format("waypoint {} {} repeats the one before it; expected distinct consecutive waypoints", i + 1,
                            point_text(pts[i].p_world)),
                pts[i].where);
  // without blending, one straight leg per segment: the motion stops at every corner
  if (r == 0) {
    std::vector<PathPtr> legs;
    for (std::size_t i = 1; i < n; ++i) legs.push_back(make_line(pts[i - 1].p_world, pts[i].p_world));
    return legs;
  }
  // turning angle and cut-back distance of every interior corner
  std::vector<double> phi(n, 0.0), cut(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec2 u_in = (pts[i].p_world - pts[i - 1].p_world).normalized();
    const Vec2 u_out = (pts[i + 1].p_world - pts[i].p_world).normalized();
    phi[i] = std::atan2(cross(u_in, u_out), u_in.dot(u_out));
    if (std::fabs(phi[i]) > M_PI - 1e-9)
      fail_data(fmt::format("the path reverses direction at waypoint {} {}; a corner cannot be blended there", i + 1,
                            point_text(pts[i].p_world)),
                pts[i].where);
    cut[i] = r * std::tan(std::fabs(phi[i]) / 2);
  }
  // each leg must hold the cut-backs of both of its corners
  for (std::size_t i = 1; i < n; ++i) {
    const double leg = (pts[i].p_world - pts[i - 1].p_world).norm();
    if (cut[i - 1] + cut[i] > leg * (1 + 1e-12)) {
      const std::size_t at = cut[i] > 0 ? i : i - 1;
      fail_data(fmt::format("--radius {} is too large for the corner at waypoint {} {}: the arcs need {} m of the leg "
                            "from waypoint {} to {}, which is {} m long; expected a smaller radius",
                            r, at + 1, point_text(pts[at].p_world), cut[i - 1] + cut[i], i, i + 1, leg),
                pts[at].where);
    }
  }
  // lines between the cut-back points, arcs at the corners
  std::vector<PathPtr> pieces;
  Vec2 current = pts[0].p_world;
  const double tiny = 1e-12 * (1 + r);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (phi[i] == 0) continue;
    const Vec2 u_in = (pts[i].p_world - pts[i - 1].p_world).normalized();
    const Vec2 a = pts[i].p_world - cut[i] * u_in;
    if ((a - current).norm() > tiny) pieces.push_back(make_line(current, a));
    // the arc's center lies on the side the corner turns to
    const double side = phi[i] > 0 ? 1.0 : -1.0;
    const Vec2 center = a + side * r * Vec2(-u_in.y(), u_in.x());
    pieces.push_back(make_arc(center, r, std::atan2(a.y() - center.y(), a.x() - center.x()), phi[i]));
    const Vec2 u_out = (pts[i + 1].p_world - pts[i].p_world).normalized();
    current = pts[i].p_world + cut[i] * u_out;
  }
  if ((pts[n - 1].p_world - current).norm() > tiny) pieces.push_back(make_line(current, pts[n - 1].p_world));
  return {make_chain(std::move(pieces))};
}

std::vector<Waypoint> read_waypoints(std::istream& in, const std::string& name, std::vector<std::string>* comments) {
  io::CsvReader reader(in, name);
  const std::size_t ix = reader.require("x"), iy = reader.require("y");
  std::vector<Waypoint> out;
  while (reader.next()) out.push_back({Vec2(reader[ix], reader[iy]), reader.where(ix)});
  if (comments != nullptr) comments->insert(comments->end(), reader.comments().begin(), reader.comments().end());
  if (out.size() < 2) fail_data(fmt::format("a polyline needs at least two waypoints; the table has {} rows", out.size()), Where{name});
  return out;
}

} // namespace rig::traj
