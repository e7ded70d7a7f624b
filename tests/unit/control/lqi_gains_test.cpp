// lqi-gains' jobs in-process against the golden files of tests/cli/lqi-gains (in the suite, CI).
#include <doctest/doctest.h>

#include <sstream>

#include "rig/control/commands.hpp"
#include "support/golden.hpp"

using namespace rig::control;

TEST_CASE("lqi_gains_c2d in-process: ZOH of the double integrator from the input, as cli.lqi-gains.c2d") {
  const auto c = golden::load("lqi-gains/c2d");
  REQUIRE(c.command == "lqi-gains c2d --dt 0.1");
  std::istringstream in(c.stdin_text);
  std::ostringstream out, err;
  C2dOptions o;
  o.dt_s = 0.1;
  CHECK(lqi_gains_c2d(o, {in, out, err, golden::provenance_of(c)}) == 0);
  CHECK(golden::difference(out.str(), c) == "");
  CHECK(out.str().find("\"generator\": \"lqi-gains ") != std::string::npos);
  CHECK(err.str().empty());
}

TEST_CASE("lqi_gains_care in-process: a bare CARE, as cli.lqi-gains.care") {
  const auto c = golden::load("lqi-gains/care");
  REQUIRE(c.command == "lqi-gains care");
  std::istringstream in(c.stdin_text);
  std::ostringstream out, err;
  CHECK(lqi_gains_care(RiccatiOptions{}, {in, out, err, golden::provenance_of(c)}) == 0);
  CHECK(golden::difference(out.str(), c) == "");
}

TEST_CASE("lqi_gains_design in-process: the thesis's Airsat LQI by name, as cli.lqi-gains.design-airsat") {
  const auto c = golden::load("lqi-gains/design-airsat");
  REQUIRE(c.command == "lqi-gains design airsat-lqi");
  std::istringstream in;
  std::ostringstream out, err;
  DesignOptions o;
  o.document = "airsat-lqi";
  CHECK(lqi_gains_design(o, {in, out, err, golden::provenance_of(c)}) == 0);
  CHECK(golden::difference(out.str(), c) == "");
}

TEST_CASE("lqi_gains_design in-process: the gains as a C header, as cli.lqi-gains.design-header") {
  const auto c = golden::load("lqi-gains/design-header");
  REQUIRE(c.command == "lqi-gains design airsat-lqi --format header --precision 9");
  std::istringstream in;
  std::ostringstream out, err;
  DesignOptions o;
  o.document = "airsat-lqi";
  o.format = GainsFormat::header;
  o.precision = 9;
  CHECK(lqi_gains_design(o, {in, out, err, golden::provenance_of(c)}) == 0);
  CHECK(golden::difference(out.str(), c) == "");
}
