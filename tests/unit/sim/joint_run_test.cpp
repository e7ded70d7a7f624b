// sim-run joint (paper 001, section 3): the fitted rig reproduces the paper's 188 ms settling,
// the fit is repeated here, no inertia meets the paper's 37 ms rise, and bad inputs are refused.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>
#include <string>

#include "rig/io/csv.hpp"
#include "rig/io/data.hpp"
#include "rig/io/error.hpp"
#include "rig/sim/joint_model.hpp"
#include "rig/sim/joint_run.hpp"
#include "run_helpers.hpp"

using rig::sim::JointModel;
using rig::sim::JointRunOptions;
using rig::sim::JointSummary;

namespace {

JointModel shipped() { return rig::sim::load_joint_model("joint-rig"); }

JointSummary run(const JointModel& m, JointRunOptions o = {}) {
  std::ostringstream log;
  return rig::sim::run_joint(m, rig::sim::joint_settings(m, o), log, rig::io::Provenance{"test", {}});
}

JointSummary run_with_radius(double r_m) {
  JointModel m = shipped();
  m.radius_of_gyration_m = r_m;
  return run(m);
}

rig::Exit exit_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const rig::Error& e) {
    return e.code();
  }
  return rig::Exit::ok;
}

// a temporary folder of its own, removed after the test
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    char tmpl[] = "/tmp/rig-joint-XXXXXX";
    path = ::mkdtemp(tmpl);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

} // namespace

TEST_CASE("the shipped rig settles in the paper's 188 ms (within 0.5 ms) and reports its rise beside the paper's 37 ms") {
  const JointModel m = shipped();
  const JointSummary s = run(m);
  CHECK(m.paper_settle_time_s == 0.188);
  CHECK(m.paper_rise_time_s == 0.037);
  CHECK(std::abs(s.settle_time_s - 0.188) < 0.5e-3);
  REQUIRE(s.rise_time_s);
  // the rise a linear spring-damper of this k and B gives with that inertia: 47.7 ms
  CHECK(*s.rise_time_s == doctest::Approx(0.0477).epsilon(0.005));
  CHECK(s.paper_settle_time_s == 0.188);
  CHECK(s.paper_rise_time_s == 0.037);
  CHECK(s.inertia_kgm2 == doctest::Approx(0.4 * 0.1179 * 0.1179));
  // friction holds the link before the run ends, within f_c / k of the spring's rest
  REQUIRE(s.at_rest_s);
  CHECK(*s.at_rest_s < m.duration_s);
  CHECK(std::abs(s.final_angle_rad) <= m.friction_Nm / m.stiffness_Nm_per_rad);
}

TEST_CASE("the fit, repeated: the radius of gyration that settles in 188 ms is the shipped one to 0.1 mm") {
  // settling grows with the inertia here (the decay rate B / 2J falls): bisect on r
  double lo = 0.10, hi = 0.13;
  REQUIRE(run_with_radius(lo).settle_time_s < 0.188);
  REQUIRE(run_with_radius(hi).settle_time_s > 0.188);
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (lo + hi);
    (run_with_radius(mid).settle_time_s < 0.188 ? lo : hi) = mid;
  }
  CHECK(std::abs(0.5 * (lo + hi) - shipped().radius_of_gyration_m) < 0.1e-3);
}

TEST_CASE("no inertia gives the paper's 37 ms rise with this k and B: the fastest is about 40.6 ms") {
  double fastest = 1;
  for (double r = 0.05; r <= 0.2; r += 0.0025) fastest = std::min(fastest, run_with_radius(r).rise_time_s.value_or(1));
  CHECK(fastest > 0.040);
  CHECK(fastest < 0.041);
}

TEST_CASE("the log: one row per sample from the release, its columns from the table, ending at rest") {
  const JointModel m = shipped();
  std::ostringstream out;
  JointRunOptions o;
  o.duration_s = 0.4;
  const JointSummary s = rig::sim::run_joint(m, rig::sim::joint_settings(m, o), out, rig::io::Provenance{"test", {}});
  std::istringstream back(out.str());
  const rig::io::Table t = rig::io::read_table(back, "log");
  REQUIRE(t.columns.size() == s.columns.size());
  for (std::size_t i = 0; i < t.columns.size(); ++i) CHECK(t.columns[i] == s.columns[i].name);
  CHECK(t.columns == std::vector<std::string>{"t", "angle", "rate", "spring_torque", "damper_torque", "friction_torque", "stuck"});
  CHECK(s.columns[1].unit == "rad");
  REQUIRE(t.rows() == 401);
  CHECK(t.data[0][0] == 0.0);
  CHECK(t.data[0][400] == 0.4);
  CHECK(t.data[1][0] == 0.5);
  CHECK(t.data[2][0] == 0.0);
  CHECK(t.data[3][0] == -11.5 * 0.5);
  CHECK(t.data[6][400] == 1.0);
  CHECK(t.data[1][400] == s.final_angle_rad);
  CHECK(s.duration_s == 0.4);
}

TEST_CASE("the step does not change the figures: 1e-3 s and 1e-5 s agree with 1e-4 s within 1 us") {
  const JointModel m = shipped();
  JointRunOptions coarse, fine;
  coarse.dt_s = 1e-3;
  fine.dt_s = 1e-5;
  const JointSummary a = run(m), b = run(m, coarse), c = run(m, fine);
  CHECK(std::abs(b.settle_time_s - a.settle_time_s) < 1e-6);
  CHECK(std::abs(c.settle_time_s - a.settle_time_s) < 1e-6);
  CHECK(std::abs(*b.rise_time_s - *a.rise_time_s) < 1e-6);
  CHECK(std::abs(*c.rise_time_s - *a.rise_time_s) < 1e-6);
}

TEST_CASE("bad settings are refused as usage errors") {
  const JointModel m = shipped();
  const auto refused = [&](JointRunOptions o) { return exit_of([&] { rig::sim::joint_settings(m, o); }); };
  JointRunOptions o;
  o.release_angle_rad = 0.002; // friction holds it: |k theta| = 0.023 N m <= f_c
  CHECK(refused(o) == rig::Exit::usage);
  o.release_angle_rad = -0.0021;
  CHECK(refused(o) == rig::Exit::ok);
  o.release_angle_rad = 1.6; // beyond the quarter-turn travel
  CHECK(refused(o) == rig::Exit::usage);
  o.release_angle_rad = NAN;
  CHECK(refused(o) == rig::Exit::usage);
  o = {};
  o.duration_s = 0;
  CHECK(refused(o) == rig::Exit::usage);
  o.duration_s = 601;
  CHECK(refused(o) == rig::Exit::usage);
  o.duration_s = 0.0005; // under one sample
  CHECK(refused(o) == rig::Exit::usage);
  o = {};
  o.dt_s = 3e-4; // does not divide the 1 ms sample period
  CHECK(refused(o) == rig::Exit::usage);
  CHECK_THROWS_WITH(rig::sim::joint_settings(m, o), "--dt 0.0003 s must divide the rig's sample period 0.001 s");
  // the model's own release angle where friction holds the link: the model is at fault
  JointModel held = m;
  held.release_angle_rad = 0.001;
  CHECK(exit_of([&] { rig::sim::joint_settings(held, {}); }) == rig::Exit::data);
}

TEST_CASE("a model with a value unmarked, out of range, missing, or of another schema is refused") {
  TempDir dir;
  const std::string text = rig::test::read_file(rig::io::find_data("joint-rig", rig::io::DataKind::model).string());
  const auto refused = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const auto at = t.find(from);
    REQUIRE(at != std::string::npos);
    t.replace(at, from.size(), to);
    const auto path = (dir.path / "m.json").string();
    std::ofstream(path) << t;
    return exit_of([&] { rig::sim::load_joint_model(path); });
  };
  CHECK(refused("\"basis\": \"fitted\"", "\"basis\": \"guess\"") == rig::Exit::data);
  CHECK(refused("\"value\": 11.5", "\"value\": 0") == rig::Exit::data);
  CHECK(refused("\"value\": 11.5", "\"velue\": 11.5") == rig::Exit::data);
  CHECK(refused("rig.joint-rig/1", "rig.model/1") == rig::Exit::data);
  CHECK(refused("\"value\": 0.5,", "\"value\": 2,") == rig::Exit::data); // the release angle beyond the travel
  CHECK(exit_of([&] { rig::sim::load_joint_model((dir.path / "none.json").string()); }) == rig::Exit::no_input);
}

TEST_CASE("the job in-process writes the bytes of the CLI golden case") {
  std::istringstream in;
  std::ostringstream out, err;
  JointRunOptions o;
  o.duration_s = 0.3;
  o.precision = 6;
  const rig::io::Streams streams{in, out, err, rig::io::Provenance{"sim-run", {"joint", "--duration", "0.3", "--precision", "6"}}};
  CHECK(rig::sim::sim_run_joint(o, streams) == 0);
  CHECK(out.str() == rig::test::read_file(std::string(RIG_CLI_CASES) + "/sim-run/joint-log.csv"));
  CHECK(err.str().empty());
}

TEST_CASE("-o and --summary: the summary on standard output beside a log file; a failed run leaves the old log") {
  TempDir dir;
  const std::string log = (dir.path / "run.csv").string();
  std::istringstream in;
  std::ostringstream out, err;
  const rig::io::Streams streams{in, out, err, rig::io::Provenance{"sim-run", {"joint"}}};
  JointRunOptions o;
  o.output = log;
  o.summary = "-";
  CHECK(rig::sim::sim_run_joint(o, streams) == 0);
  CHECK(out.str().find("\"schema\": \"rig.joint-summary/1\"") != std::string::npos);
  CHECK(out.str().find("\"paper_settle_time_s\": 0.188") != std::string::npos);
  CHECK(rig::test::read_file(log).rfind("# sim-run 0.1.0 joint\nt,angle,", 0) == 0);
  // the summary cannot be written (a folder): the run fails and run.csv is as it was
  std::ofstream(log) << "old\n";
  std::filesystem::create_directory(dir.path / "folder");
  o.summary = (dir.path / "folder").string();
  CHECK(exit_of([&] { rig::sim::sim_run_joint(o, streams); }) == rig::Exit::io);
  CHECK(rig::test::read_file(log) == "old\n");
  // the summary and the log in one file, or both on standard output
  o.summary = log;
  CHECK(exit_of([&] { rig::sim::sim_run_joint(o, streams); }) == rig::Exit::usage);
  o.output = "-";
  o.summary = "-";
  CHECK(exit_of([&] { rig::sim::sim_run_joint(o, streams); }) == rig::Exit::usage);
}
