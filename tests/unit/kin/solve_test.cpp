// kin-solve's streams in process: columns, pass-through, units, and bad input.
#include <algorithm>
#include <sstream>
#include <string>

#include <doctest/doctest.h>

#include "rig/io/csv.hpp"
#include "rig/kin/solve.hpp"
#include "rig/version.hpp"

using namespace rig::kin;

namespace {
const rig::io::Provenance kProvenance{"kin-solve", {"test"}};
std::string run(const SolveOptions& o, const std::string& in, std::string* err = nullptr) {
  std::istringstream is(in);
  std::ostringstream os, es;
  CHECK(solve(o, is, "<stdin>", os, es, kProvenance) == 0);
  if (err != nullptr) *err = es.str();
  return os.str();
}

rig::Error failure(const SolveOptions& o, const std::string& in, std::string& out) {
  std::istringstream is(in);
  std::ostringstream os, es;
  try {
    solve(o, is, "<stdin>", os, es, kProvenance);
  } catch (const rig::Error& e) {
    out = os.str();
    return e;
  }
  FAIL("expected an error");
  return rig::Error(rig::Exit::ok, "");
}

rig::io::Table table(const std::string& csv) {
  std::istringstream is(csv);
  return rig::io::read_table(is, "<out>");
}
} // namespace

TEST_CASE("forward: leg columns of doc/design.md, extra columns passed through, flags and scale") {
  const std::string out = run({}, "# from a test\nt,v,vn,omega,run\n0,0.5,0,0,7\n0.5,0,0,0,7\n");
  const auto t = table(out);
  CHECK(t.comments.front() == "# from a test");
  CHECK(t.comments.back() == kProvenance.comment());
  CHECK(t.comments.back() == "# kin-solve " + std::string(rig::version) + " test");
  for (const char* c : {"t", "v", "vn", "omega", "run", "leg0_steer", "leg3_wheel", "leg2_icr", "leg1_over_rate", "scale"})
    CHECK(t.find(c).has_value());
  CHECK(t.data[*t.find("run")][1] == 7);
  CHECK(t.data[*t.find("leg2_wheel")][0] == 0.5);
  CHECK(t.data[*t.find("leg2_wheel")][1] == 0);
  // without t there is no rate to check
  const auto untimed = table(run({}, "v,vn,omega\n0.5,0,0\n"));
  CHECK_FALSE(untimed.find("leg0_over_rate").has_value());
}

TEST_CASE("--units motor: rim speed to wheel and motor shaft speed, and back") {
  SolveOptions o;
  o.units = Units::motor;
  const auto t = table(run(o, "v,vn,omega\n0.5,0,0\n"));
  CHECK_FALSE(t.find("leg0_wheel").has_value());
  CHECK(t.data[*t.find("leg0_wheel_rad_s")][0] == doctest::Approx(0.5 / 0.05));
  CHECK(t.data[*t.find("leg0_motor_rad_s")][0] == doctest::Approx(0.5 / 0.05 * 43.8));
  SolveOptions inv = o;
  inv.inverse = true;
  const auto back = table(run(inv, run(o, "v,vn,omega\n0.5,0.1,-0.2\n")));
  CHECK(back.data[*back.find("v")][0] == doctest::Approx(0.5));
  CHECK(back.data[*back.find("vn")][0] == doctest::Approx(0.1));
  CHECK(back.data[*back.find("omega")][0] == doctest::Approx(-0.2));
}

TEST_CASE("inverse --integrate: the pose over t, replacing columns of the same name") {
  SolveOptions f;
  const std::string legs = run(f, "t,v,vn,omega\n0,0.5,0,0\n1,0.5,0,0\n2,0,0,0\n");
  SolveOptions o;
  o.inverse = true;
  o.integrate = true;
  const auto t = table(run(o, legs));
  CHECK(t.columns.back() == "theta");
  CHECK(std::count(t.columns.begin(), t.columns.end(), "v") == 1);
  CHECK(t.data[*t.find("x")][2] == doctest::Approx(1.0));
  CHECK(t.data[*t.find("residual")][1] < 1e-12);
}

TEST_CASE("the summary of flagged rows goes to the diagnostics stream only when asked") {
  SolveOptions o;
  std::string err;
  run(o, "t,v,vn,omega\n0,3,0,0\n0.01,0,3,0\n", &err);
  CHECK(err.empty());
  o.summary = true;
  run(o, "t,v,vn,omega\n0,3,0,0\n0.01,0,3,0\n", &err);
  CHECK(err.find("2 desaturated") != std::string::npos);
  CHECK(err.find("warning: steering faster than 3 rad/s: leg0 1, leg1 1, leg2 1, leg3 1") != std::string::npos);
}

TEST_CASE("bad input: each a data error with its place, nothing on the output") {
  std::string out;
  SUBCASE("a column the direction needs") {
    const auto e = failure({}, "t,v,vn\n0,1,0\n", out);
    CHECK(e.code() == rig::Exit::data);
    CHECK(e.message().find("no column 'omega'") != std::string::npos);
    SolveOptions inv;
    inv.inverse = true;
    CHECK(failure(inv, "v,vn,omega\n1,0,0\n", out).message().find("no column 'leg0_steer'") != std::string::npos);
    SolveOptions integ = inv;
    integ.integrate = true;
    const std::string legs = run({}, "v,vn,omega\n1,0,0\n");
    CHECK(failure(integ, legs, out).message().find("no column 't' in the input: --integrate needs it") != std::string::npos);
    SolveOptions posture;
    posture.posture = true;
    CHECK(failure(posture, "z,roll\n0.3,0\n", out).message().find("no column 'pitch'") != std::string::npos);
  }
  SUBCASE("NaN") {
    const auto e = failure({}, "v,vn,omega\n1,0,0\n1,nan,0\n", out);
    CHECK(e.code() == rig::Exit::data);
    CHECK(e.where().line == 3);
  }
  SUBCASE("t not increasing") {
    const auto e = failure({}, "t,v,vn,omega\n0,1,0,0\n0,1,0,0\n", out);
    CHECK(e.code() == rig::Exit::data);
    CHECK(e.message().find("increase") != std::string::npos);
  }
  SUBCASE("a posture out of reach names the row") {
    SolveOptions posture;
    posture.posture = true;
    const auto e = failure(posture, "z,roll,pitch\n0.3,0,0\n0.7,0,0\n", out);
    CHECK(e.code() == rig::Exit::data);
    CHECK(e.where().line == 3);
    CHECK(e.message().find("leg 0 cannot reach") != std::string::npos);
  }
  SUBCASE("a model that is not there") {
    SolveOptions o;
    o.model = "no-such-robot";
    CHECK(failure(o, "v,vn,omega\n1,0,0\n", out).code() == rig::Exit::no_input);
  }
  CHECK(out.empty());
}
