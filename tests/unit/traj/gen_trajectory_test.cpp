// gen_trajectory in-process against the golden files of tests/cli/gen-trajectory (in the suite, CI).
#include <doctest/doctest.h>

#include <sstream>

#include "rig/traj/generate.hpp"
#include "support/golden.hpp"

using namespace rig::traj;

namespace {
// the job's stdout for the options, with the case's provenance; nothing on the error stream
std::string run(const GenTrajectoryOptions& o, const rig_case::Case& c) {
  std::istringstream in;
  std::ostringstream out, err;
  const rig::io::Provenance p = golden::provenance_of(c);
  CHECK(gen_trajectory(o, {in, out, err, p}) == 0);
  CHECK(err.str().empty());
  // the comment the case leaves out of its comparison: this run's provenance, first
  CHECK(out.str().rfind(p.comment() + "\n", 0) == 0);
  return out.str();
}
} // namespace

TEST_CASE("gen_trajectory in-process: the thesis's sine, as cli.gen-trajectory.sine_thesis") {
  const auto c = golden::load("gen-trajectory/sine_thesis");
  REQUIRE(c.command == "gen-trajectory sine --a1 0.1 --a2 0.5 --omega 0.1 --t-end 25 --vmax 0.06 --amax 0.002 --dt 0.1 --duration 100");
  GenTrajectoryOptions o;
  o.shape = Shape::sine;
  o.a1 = 0.1, o.a2 = 0.5, o.omega = 0.1, o.t_end = 25;
  o.limits.v_max = 0.06, o.limits.a_max = 0.002;
  o.period_s = 0.1, o.duration_s = 100;
  CHECK(golden::difference(run(o, c), c) == "");
}

TEST_CASE("gen_trajectory in-process: a jerk-limited line between two points, as cli.gen-trajectory.line_jerk") {
  const auto c = golden::load("gen-trajectory/line_jerk");
  REQUIRE(c.command == "gen-trajectory line --from 0,0 --to 2,1 --vmax 0.5 --amax 0.2 --jmax 1 --dt 0.25");
  GenTrajectoryOptions o;
  o.shape = Shape::line;
  o.from = {0, 0}, o.to = {2, 1};
  o.limits.v_max = 0.5, o.limits.a_max = 0.2, o.limits.j_max = 1;
  o.period_s = 0.25;
  const std::string out = run(o, c);
  CHECK(golden::difference(out, c) == "");
  // and the comparison can fail: another end point is another trajectory
  o.to = {2, 1.5};
  CHECK(golden::difference(run(o, c), c) != "");
}
