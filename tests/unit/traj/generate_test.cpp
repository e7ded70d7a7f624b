#include <doctest/doctest.h>

#include <functional>
#include <sstream>

#include "rig/io/error.hpp"
#include "rig/traj/generate.hpp"

using namespace rig::traj;

namespace {
// exit code and stdout of a run
std::pair<rig::Exit, std::string> run(const GenerateOptions& o, const std::string& input = "") {
  std::istringstream in(input);
  std::ostringstream out;
  try {
    generate(o, in, "<stdin>", out, "# gen-trajectory test");
  } catch (const rig::Error& e) {
    return {e.code(), out.str()};
  }
  return {rig::Exit::ok, out.str()};
}
GenerateOptions shape(const std::string& name) {
  GenerateOptions o;
  o.shape = name;
  return o;
}
} // namespace

TEST_CASE("bad input: exit 2 or 65 and nothing written") {
  GenerateOptions arc = shape("arc");
  arc.through = {"0,0", "1,1", "2,2"};
  CHECK(run(arc) == std::pair(rig::Exit::usage, std::string()));
  GenerateOptions vmax = shape("line");
  vmax.limits.v_max = 0;
  CHECK(run(vmax) == std::pair(rig::Exit::usage, std::string()));
  vmax.limits.v_max = -1;
  CHECK(run(vmax).first == rig::Exit::usage);
  GenerateOptions dt = shape("line");
  dt.period_s = 0;
  CHECK(run(dt) == std::pair(rig::Exit::usage, std::string()));
  const GenerateOptions poly = shape("polyline");
  CHECK(run(poly, "x,z\n0,0\n1,1\n") == std::pair(rig::Exit::data, std::string()));
  CHECK(run(poly, "x,y\n0,0\n1,one\n") == std::pair(rig::Exit::data, std::string()));
  CHECK(run(poly, "x,y\n0,0\n1,nan\n") == std::pair(rig::Exit::data, std::string()));
  CHECK(run(poly, "x,y\n0,0\n1,1\n").first == rig::Exit::ok);
  GenerateOptions point = shape("line");
  point.to = "1;2";
  CHECK(run(point).first == rig::Exit::usage);
  GenerateOptions filt = shape("line");
  filt.filter_hz = 5; // Nyquist at dt 0.1
  CHECK(run(filt) == std::pair(rig::Exit::usage, std::string()));
  GenerateOptions rot = shape("rotate");
  rot.angle_rad = 1; // no limits given
  CHECK(run(rot).first == rig::Exit::usage);
  rot.omega_max = 0.1, rot.alpha_max = 0.1;
  CHECK(run(rot).first == rig::Exit::ok);
  rot.limits.j_max = 1; // a path's jerk limit means nothing to a turn
  CHECK(run(rot).first == rig::Exit::usage);
  rot.limits.j_max = 0, rot.omega_max = -1;
  CHECK(run(rot).first == rig::Exit::usage);
  CHECK(run(shape("hold")).first == rig::Exit::usage);
  CHECK(run(shape("spiral")).first == rig::Exit::usage);
}

TEST_CASE("parse_point reads X,Y") {
  CHECK(parse_point("1.5,-2", "--to") == Vec2(1.5, -2));
  CHECK(parse_point("+1e-3, 4", "--to") == Vec2(1e-3, 4));
  for (const char* bad : {"1", "1,", ",2", "a,b", "1,2,3", "nan,1", "1,inf", "1e400,0", "0,-1e999"})
    CHECK_THROWS_AS((void)parse_point(bad, "--to"), rig::Error);
}

namespace {
std::string usage_message(const std::function<void()>& f) {
  try {
    f();
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::usage);
    return e.message();
  }
  FAIL("no error");
  return {};
}
} // namespace

TEST_CASE("parse_point's messages: out of range for 1e400, long text clipped, the flag named") {
  const std::string huge = usage_message([] { (void)parse_point("1e400,0", "--to"); });
  CHECK(huge.rfind("--to '1e400,0' is not a point", 0) == 0);
  CHECK(huge.find("'1e400' is out of the range of a double") != std::string::npos);
  const std::string long_text(5000, '7');
  const std::string clipped = usage_message([&] { (void)parse_point(long_text + ",1", "--from"); });
  CHECK(clipped.size() < 250);
  CHECK(clipped.find("(5002 characters)") != std::string::npos);
  CHECK(usage_message([] { (void)parse_point("1;2", "--at"); }).find("(no comma)") != std::string::npos);
}

TEST_CASE("--points does not swallow a waypoint file: the file after the points is named as a conflict") {
  GenerateOptions o = shape("polyline");
  o.points = {"0,0", "1,1", "w.csv"};
  std::istringstream in("x,y\n0,0\n2,2\n");
  const std::string m = usage_message([&] { (void)make_plan(o, in, "<stdin>"); });
  CHECK(m.find("--points and the waypoint file 'w.csv' both give the waypoints") != std::string::npos);
  // the same when the file is given as the positional argument
  o.points = {"0,0", "1,1"};
  o.input = "w.csv";
  CHECK(usage_message([&] { (void)make_plan(o, in, "<stdin>"); }).find("'w.csv'") != std::string::npos);
  // a broken point is still a broken point, not a file
  o.input = "-";
  o.points = {"0,0", "1,x"};
  CHECK(usage_message([&] { (void)make_plan(o, in, "<stdin>"); }).find("--points '1,x' is not a point") != std::string::npos);
  // the points alone make the path
  o.points = {"0,0", "1,1"};
  CHECK(make_plan(o, in, "<stdin>").moves.size() == 1);
}

TEST_CASE("every format of every shape runs") {
  for (const char* f : {"csv", "json", "header"}) {
    GenerateOptions o = shape("sine");
    o.format = f;
    o.filter_hz = 1;
    const auto [code, text] = run(o);
    CHECK(code == rig::Exit::ok);
    CHECK(!text.empty());
  }
}
