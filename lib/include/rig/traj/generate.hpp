#pragma once
// gen-trajectory as a library call: options of the command line -> plan -> samples -> output.
#include <iosfwd>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "rig/traj/profile.hpp"
#include "rig/traj/sampler.hpp"

namespace rig::traj {

//! The options of gen-trajectory, as given on its command line (points as "X,Y" text).
struct GenerateOptions {
  std::string shape; //!< line arc polyline sine parabola rotate hold

  // line
  std::string from = "0,0", to = "1,0";
  // arc: three points, or center/radius/start/sweep
  std::vector<std::string> through;
  std::string center;
  double radius_m = 0, start_rad = 0, sweep_rad = 0;
  // polyline: points (or a CSV with x,y on `input`), corner blend radius
  std::vector<std::string> points;
  std::string input = "-";
  double blend_radius_m = 0;
  // sine and parabola (the thesis's eq. 4.2.4 and its parabola)
  double a1 = 0.1, omega = 0.1, t_end = 25;
  std::optional<double> a2; //!< default 0.5 for sine, 0.03 for parabola (the thesis's values)
  // rotate and hold
  double angle_rad = 0;
  std::string at = "0,0";
  double theta0_rad = 0;

  // timing
  ProfileLimits limits{.v_max = 0.06, .a_max = 0.002, .j_max = 0, .v_start = 0, .v_end = 0};
  double period_s = 0.1;
  double duration_s = 0;
  // heading
  std::string heading = "tangent";
  double omega_max = std::numeric_limits<double>::infinity();
  double alpha_max = std::numeric_limits<double>::infinity();
  // filtering and output
  double filter_hz = 0;
  std::string format = "csv";
  int precision = 0;
  std::string name = "traj"; //!< prefix of the C header's identifiers
  std::string scalar = "float"; //!< the C header's type: float or double
};

//! Parses "X,Y" (a usage error naming `flag` otherwise).
Vec2 parse_point(const std::string& text, const std::string& flag);

//! Checks the options and builds the plan (usage errors name the flag; waypoint CSV errors are
//! data errors at file:line:col). `in` is read only by polyline without --points.
Plan make_plan(const GenerateOptions& options, std::istream& in, const std::string& in_name);

//! The whole job: builds the plan, samples it, filters if asked, writes the chosen format.
int generate(const GenerateOptions& options, std::istream& in, const std::string& in_name, std::ostream& out,
             const std::string& provenance);

} // namespace rig::traj
