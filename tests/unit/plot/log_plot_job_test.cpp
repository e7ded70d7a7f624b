// log_plot in-process against the SVG goldens of tests/cli/log-plot (in the suite, CI).
#include <doctest/doctest.h>

#include <sstream>

#include "rig/plot/log_plot.hpp"
#include "support/golden.hpp"

using namespace rig::plot;

TEST_CASE("log_plot in-process: an x-y overlay of a run and its reference, as cli.log-plot.xy") {
  const auto c = golden::load("log-plot/xy");
  REQUIRE(c.command == "log-plot --xy x,y --xy x_ref,y_ref $CASE_DIR/run.csv");
  LogPlotOptions o;
  o.plot.paths = {{"x", "y"}, {"x_ref", "y_ref"}};
  o.plot.files = {golden::case_dir("log-plot") + "/run.csv"};
  std::istringstream in;
  std::ostringstream out, err;
  CHECK(log_plot(o, {in, out, err, golden::provenance_of(c)}) == 0);
  CHECK(out.str() == golden::expected_stdout(c)); // the SVG, byte for byte
  CHECK(err.str().empty());
}

TEST_CASE("log_plot in-process: stacked panels sharing t, with a limit line, as cli.log-plot.panels") {
  const auto c = golden::load("log-plot/panels");
  REQUIRE(c.command == "log-plot --y x,x_ref --panel theta,omega --panel voltage --hline '12:12 V' $CASE_DIR/run.csv");
  LogPlotOptions o;
  o.plot.panels = {{"x", "x_ref"}, {"theta", "omega"}, {"voltage"}};
  o.plot.hlines = {{2, HLine{12, "12 V"}}};
  // the log on the job's input stream this time (one log: its name is in no legend)
  std::istringstream in(rig_case::read_file(golden::case_dir("log-plot") + "/run.csv"));
  std::ostringstream out, err;
  CHECK(log_plot(o, {in, out, err, {"log-plot", {}}}) == 0);
  CHECK(out.str() == golden::expected_stdout(c));
  // and the comparison can fail: the limit line in another panel is another picture
  o.plot.hlines = {{1, HLine{12, "12 V"}}};
  std::istringstream again(rig_case::read_file(golden::case_dir("log-plot") + "/run.csv"));
  std::ostringstream moved;
  CHECK(log_plot(o, {again, moved, err, {"log-plot", {}}}) == 0);
  CHECK(moved.str() != golden::expected_stdout(c));
}
