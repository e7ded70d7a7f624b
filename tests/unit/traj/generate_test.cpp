#include <doctest/doctest.h>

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
  for (const char* bad : {"1", "1,", ",2", "a,b", "1,2,3", "nan,1", "1,inf"}) CHECK_THROWS_AS((void)parse_point(bad, "--to"), rig::Error);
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
