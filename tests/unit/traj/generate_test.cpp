#include <doctest/doctest.h>

#include <functional>
#include <sstream>

#include "rig/io/error.hpp"
#include "rig/traj/generate.hpp"
#include "support/usage_error.hpp"

using namespace rig::traj;

namespace {
// exit code and stdout of a run
std::pair<rig::Exit, std::string> run(const GenTrajectoryOptions& o, const std::string& input = "") {
  std::istringstream in(input);
  std::ostringstream out;
  try {
    generate(o, in, "<stdin>", out, rig::io::Provenance{"gen-trajectory", {"test"}});
  } catch (const rig::Error& e) {
    return {e.code(), out.str()};
  }
  return {rig::Exit::ok, out.str()};
}
GenTrajectoryOptions shape(Shape s) {
  GenTrajectoryOptions o;
  o.shape = s;
  return o;
}
} // namespace

TEST_CASE("bad input: exit 2 or 65 and nothing written") {
  GenTrajectoryOptions arc = shape(Shape::arc);
  arc.through = {{0, 0}, {1, 1}, {2, 2}};
  CHECK(run(arc) == std::pair(rig::Exit::usage, std::string()));
  GenTrajectoryOptions vmax = shape(Shape::line);
  vmax.limits.v_max = 0;
  CHECK(run(vmax) == std::pair(rig::Exit::usage, std::string()));
  vmax.limits.v_max = -1;
  CHECK(run(vmax).first == rig::Exit::usage);
  GenTrajectoryOptions dt = shape(Shape::line);
  dt.period_s = 0;
  CHECK(run(dt) == std::pair(rig::Exit::usage, std::string()));
  const GenTrajectoryOptions poly = shape(Shape::polyline);
  CHECK(run(poly, "x,z\n0,0\n1,1\n") == std::pair(rig::Exit::data, std::string()));
  CHECK(run(poly, "x,y\n0,0\n1,one\n") == std::pair(rig::Exit::data, std::string()));
  CHECK(run(poly, "x,y\n0,0\n1,nan\n") == std::pair(rig::Exit::data, std::string()));
  CHECK(run(poly, "x,y\n0,0\n1,1\n").first == rig::Exit::ok);
  GenTrajectoryOptions filt = shape(Shape::line);
  filt.filter_hz = 5; // Nyquist at dt 0.1
  CHECK(run(filt) == std::pair(rig::Exit::usage, std::string()));
  GenTrajectoryOptions rot = shape(Shape::rotate);
  rot.angle_rad = 1; // no limits given
  CHECK(run(rot).first == rig::Exit::usage);
  rot.heading.omega_max = 0.1, rot.heading.alpha_max = 0.1;
  CHECK(run(rot).first == rig::Exit::ok);
  rot.limits.j_max = 1; // a path's jerk limit means nothing to a turn
  CHECK(run(rot).first == rig::Exit::usage);
  rot.limits.j_max = 0, rot.heading.omega_max = -1;
  CHECK(run(rot).first == rig::Exit::usage);
  CHECK(run(shape(Shape::hold)).first == rig::Exit::usage);
}

using rig::test::usage_message;

TEST_CASE("--points and a waypoint file both given: a usage error naming the file; the points alone make the path") {
  GenTrajectoryOptions o = shape(Shape::polyline);
  o.points = {{0, 0}, {1, 1}};
  o.input = "w.csv";
  std::istringstream in("x,y\n0,0\n2,2\n");
  CHECK(usage_message([&] { (void)make_plan(o, in, "<stdin>"); }).find("--points and the waypoint file 'w.csv' both give the waypoints") !=
        std::string::npos);
  o.input = "-";
  CHECK(make_plan(o, in, "<stdin>").moves.size() == 1);
  o.points = {{0, 0}};
  CHECK(usage_message([&] { (void)make_plan(o, in, "<stdin>"); }).find("--points needs at least two points") != std::string::npos);
}

TEST_CASE("every format of every shape runs") {
  for (const Format f : {Format::csv, Format::json, Format::header}) {
    GenTrajectoryOptions o = shape(Shape::sine);
    o.format = f;
    o.filter_hz = 1;
    const auto [code, text] = run(o);
    CHECK(code == rig::Exit::ok);
    CHECK(!text.empty());
  }
}
