#pragma once
// Polylines through waypoints, their corners blended by arcs (gen-trajectory polyline).
#include <iosfwd>
#include <string>
#include <vector>

#include "rig/io/error.hpp"
#include "rig/traj/path.hpp"

namespace rig::traj {

//! A waypoint and where it came from (a CSV cell or a command-line flag), for diagnostics.
struct Waypoint {
  Vec2 p_world{0, 0};
  Where where;
};

//! The legs of a polyline through `points` (at least two, consecutive ones distinct).
//! With `blend_radius_m` > 0 every corner is replaced by a tangent arc of that radius, giving
//! ONE tangent-continuous path; with 0 each straight leg is its own path (the motion stops at
//! every corner). A radius too large for its legs, or a corner that reverses direction, is a
//! data error at that waypoint.
std::vector<PathPtr> make_polyline(const std::vector<Waypoint>& points, double blend_radius_m);

//! Reads waypoints from a CSV table with columns x and y (other columns are ignored); its
//! comment lines are added to `comments`, to be carried into the output.
std::vector<Waypoint> read_waypoints(std::istream& in, const std::string& name, std::vector<std::string>* comments = nullptr);

} // namespace rig::traj
