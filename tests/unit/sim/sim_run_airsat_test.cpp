// sim_run_airsat in-process against the golden log of tests/cli/sim-run (in the suite, CI), and
// what a failed run leaves of its files.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rig/io/error.hpp"
#include "rig/sim/sim_run_airsat.hpp"
#include "support/golden.hpp"

using namespace rig::sim;
namespace fs = std::filesystem;

TEST_CASE("sim_run_airsat in-process: a short hold logged every 50 ticks, as cli.sim-run.hold-log") {
  const auto c = golden::load("sim-run/hold-log");
  REQUIRE(c.command == "cp $CASE_DIR/gains.json g.json && sim-run airsat --gains g.json --log-every 50");
  AirsatRunOptions o;
  o.gains = golden::case_dir("sim-run") + "/gains.json";
  o.run.log_every = 50;
  std::istringstream in(c.stdin_text);
  std::ostringstream out, err;
  const rig::io::Provenance p = golden::provenance_of(c);
  CHECK(sim_run_airsat(o, {in, out, err, p}) == 0);
  CHECK(golden::difference(out.str(), c) == "");
  CHECK(out.str().rfind(p.comment() + "\n", 0) == 0);
  CHECK(err.str().empty());
}

TEST_CASE("sim_run_airsat: -o and --summary files appear whole on success and stay as they were on failure") {
  const fs::path dir = fs::temp_directory_path() / "rig-sim-run-airsat-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto slurp = [](const fs::path& p) { return rig_case::read_file(p); };
  std::ofstream(dir / "run.csv") << "old\n";
  std::ofstream(dir / "s.json") << "old\n";
  AirsatRunOptions o;
  o.gains = golden::case_dir("sim-run") + "/gains.json";
  o.output = (dir / "run.csv").string();
  o.summary = (dir / "s.json").string();
  std::ostringstream out, err;
  // a bad reference row
  std::istringstream bad("t,x,y,theta,vx,vy,omega\n0,0,0,0,0,0,0\n1,nan,0,0,0,0,0\n");
  CHECK_THROWS_AS(sim_run_airsat(o, {bad, out, err, {"sim-run", {}}}), rig::Error);
  CHECK(slurp(dir / "run.csv") == "old\n");
  CHECK(slurp(dir / "s.json") == "old\n");
  // a run longer than --max-time
  o.run.max_time_s = 1;
  std::istringstream ref("t,x,y,theta,vx,vy,omega\n0,0,0,0,0,0,0\n1,0,0,0,0,0,0\n");
  CHECK_THROWS_AS(sim_run_airsat(o, {ref, out, err, {"sim-run", {}}}), rig::Error);
  CHECK(slurp(dir / "run.csv") == "old\n");
  CHECK(slurp(dir / "s.json") == "old\n");
  // a diverged run (exit 1)
  o.run.max_time_s = 3600;
  o.gains = golden::case_dir("sim-run") + "/negated-gains.json";
  std::istringstream step("t,x,y,theta,vx,vy,omega\n0,0,0,0,0,0,0\n40,0.5,0,0,0,0,0\n");
  try {
    sim_run_airsat(o, {step, out, err, {"sim-run", {}}});
    FAIL("no error");
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::failed);
  }
  CHECK(slurp(dir / "run.csv") == "old\n");
  CHECK(slurp(dir / "s.json") == "old\n");
  CHECK(out.str().empty()); // nothing of the log went to the stream
  // a good run replaces both
  o.gains = golden::case_dir("sim-run") + "/gains.json";
  std::istringstream good("t,x,y,theta,vx,vy,omega\n0,0,0,0,0,0,0\n1,0,0,0,0,0,0\n");
  CHECK(sim_run_airsat(o, {good, out, err, {"sim-run", {"airsat"}}}) == 0);
  CHECK(slurp(dir / "run.csv").rfind("# sim-run ", 0) == 0);
  CHECK(slurp(dir / "s.json").find("\"schema\": \"rig.sim-summary/1\"") != std::string::npos);
  CHECK(out.str().empty());
  fs::remove_all(dir);
}

TEST_CASE("sim_run_airsat: gains \"-\" come on the job's input stream, the reference from its file") {
  const fs::path dir = fs::temp_directory_path() / "rig-sim-run-airsat-stdin-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "ref.csv") << "t,x,y,theta,vx,vy,omega\n0,0,0,0,0,0,0\n1,0.001,0,0,0,0,0\n";
  const std::string gains_file = golden::case_dir("sim-run") + "/gains.json";
  AirsatRunOptions o;
  o.reference = (dir / "ref.csv").string();
  o.run.log_every = 20;
  std::istringstream none;
  std::ostringstream from_file, err;
  o.gains = gains_file;
  CHECK(sim_run_airsat(o, {none, from_file, err, {"sim-run", {}}}) == 0);
  std::istringstream gains(rig_case::read_file(gains_file));
  std::ostringstream from_stream;
  o.gains = "-";
  CHECK(sim_run_airsat(o, {gains, from_stream, err, {"sim-run", {}}}) == 0);
  CHECK(from_stream.str() == from_file.str());
  CHECK(from_file.str().size() > 200);
  fs::remove_all(dir);
}
