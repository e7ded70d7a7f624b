#pragma once
// gen-trajectory as a library call: typed options -> plan -> samples -> output.
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rig/io/c_header.hpp"
#include "rig/io/streams.hpp"
#include "rig/traj/export.hpp"
#include "rig/traj/heading.hpp"
#include "rig/traj/path.hpp"
#include "rig/traj/profile.hpp"
#include "rig/traj/sampler.hpp"

namespace rig::traj {

//! The shapes of gen-trajectory, one per subcommand.
enum class Shape { line, arc, polyline, sine, parabola, rotate, hold };

//! The subcommand's name of a shape ("line").
std::string_view shape_name(Shape shape);

//! The options of gen-trajectory (man/man1/gen-trajectory.1), as values.
struct GenTrajectoryOptions {
  Shape shape = Shape::line;

  // line
  Vec2 from{0, 0}, to{1, 0};
  // arc: three points, or center/radius/start/sweep
  std::vector<Vec2> through;
  std::optional<Vec2> center;
  double radius_m = 0, start_rad = 0, sweep_rad = 0;
  // polyline: points (or a CSV with x,y on `input`), corner blend radius
  std::vector<Vec2> points;
  std::string input = "-";
  double blend_radius_m = 0;
  // sine and parabola (the thesis's eq. 4.2.4 and its parabola)
  double a1 = 0.1, omega = 0.1, t_end = 25;
  std::optional<double> a2; //!< default 0.5 for sine, 0.03 for parabola (the thesis's values)
  // rotate and hold
  double angle_rad = 0;
  Vec2 at{0, 0};
  double theta0_rad = 0;

  // timing
  ProfileLimits limits{.v_max = 0.06, .a_max = 0.002, .j_max = 0, .v_start = 0, .v_end = 0};
  double period_s = 0.1;
  double duration_s = 0;
  //! tangent or fixed, with its rate limits (unlimited by default)
  HeadingSpec heading;
  // filtering and output
  double filter_hz = 0;
  Format format = Format::csv;
  int precision = 0;
  std::string name = "traj"; //!< prefix of the C header's identifiers
  io::CScalar scalar = io::CScalar::float_type; //!< the C header's type
  std::string output = "-";  //!< the output file; replaced only when the run succeeds
};

//! Checks the options and builds the plan (usage errors name the flag; waypoint CSV errors are
//! data errors at file:line:col). `in` is read only by polyline without points.
Plan make_plan(const GenTrajectoryOptions& options, std::istream& in, const std::string& in_name);

//! The job on open streams: builds the plan, samples it, filters if asked, writes the format.
int generate(const GenTrajectoryOptions& options, std::istream& in, const std::string& in_name, std::ostream& out,
             const io::Provenance& provenance);

//! The whole program: opens the waypoint input (polyline without points) and the output, then
//! generate(); the output file appears only when all went well.
int gen_trajectory(const GenTrajectoryOptions& options, const io::Streams& streams);

} // namespace rig::traj
