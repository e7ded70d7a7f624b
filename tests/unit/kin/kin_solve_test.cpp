// kin_solve in-process against the golden files of tests/cli/kin-solve (in the suite, CI).
#include <doctest/doctest.h>

#include <sstream>

#include "rig/kin/solve.hpp"
#include "support/golden.hpp"

using namespace rig::kin;

TEST_CASE("kin_solve in-process: the forward twist of the input table, as cli.kin-solve.forward") {
  const auto c = golden::load("kin-solve/forward");
  REQUIRE(c.command == "kin-solve");
  std::istringstream in(c.stdin_text);
  std::ostringstream out, err;
  CHECK(kin_solve(KinSolveOptions{}, {in, out, err, golden::provenance_of(c)}) == 0);
  CHECK(golden::difference(out.str(), c) == "");
  CHECK(err.str().empty()); // the summary only when asked
}

TEST_CASE("kin_solve in-process: the twist given about a body point, as cli.kin-solve.forward-centre") {
  const auto c = golden::load("kin-solve/forward-centre");
  REQUIRE(c.command == "kin-solve --centre -0.375,0.2125");
  std::istringstream in(c.stdin_text);
  std::ostringstream out, err;
  KinSolveOptions o;
  o.solve.centre = {-0.375, 0.2125};
  CHECK(kin_solve(o, {in, out, err, golden::provenance_of(c)}) == 0);
  CHECK(golden::difference(out.str(), c) == "");
  // about the body's centre instead, the legs differ
  std::istringstream again(c.stdin_text);
  std::ostringstream other;
  CHECK(kin_solve(KinSolveOptions{}, {again, other, err, golden::provenance_of(c)}) == 0);
  CHECK(golden::difference(other.str(), c) != "");
}
