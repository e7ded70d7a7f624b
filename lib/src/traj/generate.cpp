// gen-trajectory's job: the shape and its options become a plan of moves, which is sampled,
// optionally filtered, and written as CSV, JSON or a C header.
#include <array>
#include <cmath>
#include <istream>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "rig/io/c_header.hpp"
#include "rig/io/error.hpp"
#include "rig/io/files.hpp"
#include "rig/io/flag_checks.hpp"
#include "rig/traj/butterworth.hpp"
#include "rig/traj/export.hpp"
#include "rig/traj/generate.hpp"
#include "rig/traj/polyline.hpp"

namespace rig::traj {

namespace {

void check_rate_limit(double value, const char* flag) {
  if (!(value > 0)) fail_usage(fmt::format("{} {} is not positive; expected a limit > 0", flag, value));
}

// one move along a path, from v_start to v_end
Move path_move(PathPtr path, const ProfileLimits& limits) {
  Move m;
  m.profile = plan_profile(path->length(), limits);
  m.path = std::move(path);
  return m;
}

std::vector<Waypoint> waypoints(const GenTrajectoryOptions& o, std::istream& in, const std::string& in_name,
                                std::vector<std::string>* comments) {
  if (o.points.empty()) return read_waypoints(in, in_name, comments);
  if (o.input != "-")
    fail_usage(fmt::format("--points and the waypoint file '{}' both give the waypoints; expected one of them",
                           io::clip_text(o.input)));
  std::vector<Waypoint> pts;
  for (std::size_t i = 0; i < o.points.size(); ++i) pts.push_back({o.points[i], Where{fmt::format("--points (point {})", i + 1)}});
  if (pts.size() < 2) fail_usage(fmt::format("--points needs at least two points; got {}", pts.size()));
  return pts;
}

} // namespace

std::string_view shape_name(Shape shape) {
  switch (shape) {
    case Shape::line: return "line";
    case Shape::arc: return "arc";
    case Shape::polyline: return "polyline";
    case Shape::sine: return "sine";
    case Shape::parabola: return "parabola";
    case Shape::rotate: return "rotate";
    case Shape::hold: return "hold";
  }
  return "line";
}

Plan make_plan(const GenTrajectoryOptions& o, std::istream& in, const std::string& in_name) {
  Plan plan;
  plan.period_s = o.period_s;
  plan.duration_s = o.duration_s;
  if (!(o.period_s > 0) || !std::isfinite(o.period_s))
    fail_usage(fmt::format("--dt {} is not positive; expected the sample period in s > 0", o.period_s));
  plan.heading = o.heading;
  constexpr double unlimited = std::numeric_limits<double>::infinity();
  if (o.heading.omega_max != unlimited) check_rate_limit(o.heading.omega_max, "--omega-max");
  if (o.heading.alpha_max != unlimited) check_rate_limit(o.heading.alpha_max, "--alpha-max");
  const Shape shape = o.shape;
  if (shape == Shape::line) {
    plan.moves.push_back(path_move(make_line(o.from, o.to), o.limits));
  } else if (shape == Shape::arc) {
    if (!o.through.empty()) {
      if (o.through.size() != 3) fail_usage(fmt::format("--through takes three points X,Y X,Y X,Y; got {}", o.through.size()));
      if (o.center) fail_usage("--through and --center both describe the arc; expected one of them");
      plan.moves.push_back(path_move(make_arc_through(o.through[0], o.through[1], o.through[2]), o.limits));
    } else if (o.center) {
      plan.moves.push_back(path_move(make_arc(*o.center, o.radius_m, o.start_rad, o.sweep_rad), o.limits));
    } else {
      fail_usage("arc needs --through X,Y X,Y X,Y, or --center X,Y --radius R --start RAD --sweep RAD");
    }
  } else if (shape == Shape::polyline) {
    // one move for a blended path; with sharp corners one rest-to-rest move per leg
    const auto legs = make_polyline(waypoints(o, in, in_name, &plan.comments), o.blend_radius_m);
    for (std::size_t i = 0; i < legs.size(); ++i) {
      ProfileLimits l = o.limits;
      if (i > 0) l.v_start = 0;
      if (i + 1 < legs.size()) l.v_end = 0;
      plan.moves.push_back(path_move(legs[i], l));
    }
  } else if (shape == Shape::sine) {
    plan.moves.push_back(path_move(make_arc_length_path(make_sine_curve(o.a1, o.a2.value_or(0.5), o.omega, o.t_end)), o.limits));
  } else if (shape == Shape::parabola) {
    plan.moves.push_back(path_move(make_arc_length_path(make_parabola_curve(o.a1, o.a2.value_or(0.03), o.t_end)), o.limits));
  } else if (shape == Shape::rotate) {
    // a turn in place with its own trapezoid (thesis 7.2.1: 30 degrees, alpha 0.015, omega 0.075)
    if (!(o.angle_rad != 0) || !std::isfinite(o.angle_rad)) fail_usage(fmt::format("--angle {} is not a nonzero angle in rad", o.angle_rad));
    if (o.limits.j_max > 0)
      fail_usage("rotate: --jmax limits the jerk along a path; a turn in place is shaped by --omega-max and --alpha-max");
    if (std::isinf(o.heading.omega_max) || std::isinf(o.heading.alpha_max))
      fail_usage("rotate needs --omega-max and --alpha-max (e.g. --omega-max 0.075 --alpha-max 0.015)");
    Move m;
    m.profile = plan_trapezoid(std::fabs(o.angle_rad), ProfileLimits{.v_max = o.heading.omega_max, .a_max = o.heading.alpha_max});
    m.position = o.at;
    m.theta_start_rad = o.theta0_rad;
    m.direction = o.angle_rad > 0 ? 1.0 : -1.0;
    plan.moves.push_back(m);
  } else if (shape == Shape::hold) {
    if (!(o.duration_s > 0)) fail_usage("hold needs --duration T > 0 in s");
    plan.start_position = o.at;
  }
  if (!std::isfinite(o.theta0_rad)) fail_usage(fmt::format("--theta {} is not a finite angle in rad", o.theta0_rad));
  plan.start_theta_rad = o.theta0_rad;
  return plan;
}

int generate(const GenTrajectoryOptions& o, std::istream& in, const std::string& in_name, std::ostream& out,
             const io::Provenance& provenance) {
  const Format format = o.format;
  if (!(o.filter_hz >= 0) || !std::isfinite(o.filter_hz))
    fail_usage(fmt::format("--filter-hz {} is not a cutoff frequency >= 0 in Hz", o.filter_hz));
  // the header's name and type are checked before anything is sampled
  if (format == Format::header) (void)io::CHeader(o.name.empty() ? "traj" : o.name, "trajectory", o.scalar, o.precision, "--name");
  const Plan plan = make_plan(o, in, in_name);
  Sampler sampler(plan);
  ExportInfo info{.comments = plan.comments,
                  .provenance = provenance,
                  .shape = std::string(shape_name(o.shape)),
                  .period_s = plan.period_s,
                  .length_m = 0,
                  .motion_time_s = sampler.motion_time_s(),
                  .precision = o.precision,
                  .name = o.name,
                  .scalar = o.scalar,
                  .limits = o.limits,
                  .heading = o.heading};
  for (const Move& m : plan.moves)
    if (m.path) info.length_m += m.path->length();
  if (o.filter_hz > 0) butter_lowpass(2, o.filter_hz, 1.0 / plan.period_s); // checks the cutoff before sampling
  // CSV streams; the filter and the other formats need every sample
  if (format == Format::csv && o.filter_hz == 0) {
    write_csv(sampler, out, info);
    return 0;
  }
  std::vector<Sample> samples;
  Sample s;
  while (sampler.next(s)) samples.push_back(s);
  if (o.filter_hz > 0) filter_velocities(samples, o.filter_hz, plan.period_s);
  if (format == Format::csv) write_csv(samples, out, info);
  else if (format == Format::json) write_json(samples, out, info);
  else write_c_header(samples, out, info);
  return 0;
}

int gen_trajectory(const GenTrajectoryOptions& o, const io::Streams& streams) {
  // waypoints come on the input only for a polyline without points; no other shape touches it
  std::optional<io::Input> in;
  if (o.shape == Shape::polyline && o.points.empty()) in.emplace(o.input, streams.in);
  io::Output out(o.output, streams.out);
  generate(o, in ? in->stream() : streams.in, in ? in->name() : std::string("<stdin>"), out.stream(), streams.provenance);
  out.commit();
  return 0;
}

} // namespace rig::traj
