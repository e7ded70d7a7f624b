// Bad input: clear errors with doc/design.md's exit codes.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>

#include <fmt/format.h>

#include "rig/io/data.hpp"
#include "rig/sim/airsat_model.hpp"
#include "run_helpers.hpp"

using rig::Exit;

namespace {

Exit code_of(const std::function<void()>& f, std::string* message = nullptr) {
  try {
    f();
  } catch (const rig::Error& e) {
    if (message != nullptr) *message = e.diagnostic("sim-run");
    return e.code();
  }
  return Exit::ok;
}

void run_ref(const std::string& csv) { rig::test::run_sim(rig::test::thesis_gains(), csv, rig::sim::Scenario{}); }

} // namespace

TEST_CASE("reference CSV: missing columns, non-increasing t, NaN") {
  std::string msg;
  CHECK(code_of([] { run_ref("t,x,y,theta,vx,vy\n0,0,0,0,0,0\n"); }, &msg) == Exit::data);
  CHECK(msg.find("omega") != std::string::npos);
  CHECK(code_of([] { run_ref("t,x,y,theta,vx,vy,omega\n0,0,0,0,0,0,0\n0.1,0,0,0,0,0,0\n0.1,0,0,0,0,0,0\n"); }, &msg) == Exit::data);
  CHECK(msg.find("ref.csv:4") != std::string::npos);
  CHECK(code_of([] { run_ref("t,x,y,theta,vx,vy,omega\n0,0,0,0,0,0,0\n0.1,nan,0,0,0,0,0\n"); }, &msg) == Exit::data);
  CHECK(code_of([] { run_ref("t,x,y,theta,vx,vy,omega\n"); }, &msg) == Exit::data);
}

TEST_CASE("gains of the wrong shape, names or rate") {
  const auto gains = [](const std::string& text) {
    rig::sim::read_gains(rig::io::parse_json(text, "gains.json"), 0.01);
  };
  const std::string head = R"({"schema":"rig.gains/1","plant":"airsat","dt":null,"states":["x","y","theta","vx","vy","omega"],"inputs":["Fx","Fy","tau"],"integrated":["x","y","theta"],)";
  const std::string ks = R"("K_state":[[1,0,0,1,0,0],[0,1,0,0,1,0],[0,0,1,0,0,1]],)";
  std::string msg;
  CHECK(code_of([&] { gains(head + ks + R"("K_integral":[[1,0,0],[0,1,0],[0,0,1]]})"); }) == Exit::ok);
  CHECK(code_of([&] { gains(head + R"("K_state":[[1,0,0,1,0,0],[0,1,0,0,1,0]],"K_integral":[[1,0,0],[0,1,0],[0,0,1]]})"); }, &msg) == Exit::data);
  CHECK(msg.find("K_state") != std::string::npos);
  CHECK(code_of([&] { gains(head + ks + R"("K_integral":[[1,0],[0,1],[0,0]]})"); }, &msg) == Exit::data);
  CHECK(code_of([&] { gains(R"({"schema":"rig.gains/1","states":["x","y"]})"); }, &msg) == Exit::data);
  CHECK(msg.find("states") != std::string::npos);
  std::string discrete = head + ks + R"("K_integral":[[1,0,0],[0,1,0],[0,0,1]]})";
  discrete.replace(discrete.find("\"dt\":null"), 9, "\"dt\":0.1");
  CHECK(code_of([&] { gains(discrete); }, &msg) == Exit::data);
  CHECK(msg.find("0.01") != std::string::npos);
  CHECK(code_of([] { rig::sim::load_gains("/nonexistent/gains.json", 0.01); }) == Exit::no_input);
}

TEST_CASE("gains: entries under 1e-15 of their matrix's largest are residue and read as zero") {
  const std::string head = R"({"schema":"rig.gains/1","plant":"airsat","dt":null,"states":["x","y","theta","vx","vy","omega"],"inputs":["Fx","Fy","tau"],"integrated":["x","y","theta"],)";
  // as older lqi-gains wrote them: 1e-28 where the decoupled plant gives exact zeros
  const auto g = rig::sim::read_gains(rig::io::parse_json(head + R"("K_state":[[164.9,0,1e-28,362.1,0,-2e-28],[0,164.9,-1e-28,0,362.1,3e-28],[1e-27,0,0.112,0,0,7.75]],)"
                                                                 R"("K_integral":[[-35.8,0,1e-30],[0,-35.8,0],[0,0,-3.47e-5]]})", "old.json"), 0.01);
  CHECK(g.K_state[0][2] == 0.0);
  CHECK(g.K_state[0][5] == 0.0);
  CHECK(g.K_state[1][2] == 0.0);
  CHECK(g.K_state[1][5] == 0.0);
  CHECK(g.K_state[2][0] == 0.0);
  CHECK(g.K_state[0][0] == 164.9);
  CHECK(g.K_integral[0][2] == 0.0);
  // small but real: the thesis's weakly weighted heading integral
  CHECK(g.K_integral[2][2] == -3.47e-5);
  // the rule is relative to each matrix: 1e-13 against 35.8 stays
  const auto h = rig::sim::read_gains(rig::io::parse_json(head + R"("K_state":[[1,0,0,1,0,0],[0,1,0,0,1,0],[0,0,1,0,0,1]],)"
                                                                 R"("K_integral":[[-35.8,0,0],[0,-35.8,0],[0,0,-1e-13]]})", "new.json"), 0.01);
  CHECK(h.K_integral[2][2] == -1e-13);
}

TEST_CASE("scenario: unknown keys and bad values name their JSON path") {
  std::string msg;
  const auto sc = [](const std::string& text) { rig::sim::parse_scenario(text, "s.json"); };
  CHECK(code_of([&] { sc(R"({"schema":"rig.scenario/1","evnts":[]})"); }, &msg) == Exit::data);
  CHECK(msg.find("unknown key \"evnts\"") != std::string::npos);
  CHECK(code_of([&] { sc(R"({"schema":"rig.scenario/1","events":[{"type":"torque","t":1,"torq":2}]})"); }, &msg) == Exit::data);
  CHECK(msg.find("/events/0") != std::string::npos);
  CHECK(code_of([&] { sc(R"({"schema":"rig.scenario/1","events":[{"type":"valve_fault","valve":"+z","mode":"stuck_open"}]})"); }, &msg) == Exit::data);
  CHECK(code_of([&] { sc(R"({"schema":"rig.scenario/1","sensing":{"position":"gps"}})"); }, &msg) == Exit::data);
  CHECK(code_of([&] { sc(R"({"schema":"rig.scenario/1","events":[{"type":"force","t":1,"f_world_N":[1]}]})"); }, &msg) == Exit::data);
  CHECK(code_of([] { rig::sim::load_scenario("no-such-scenario"); }) == Exit::no_input);
  for (const char* name : {"chapter7", "chapter7-cutoff", "chapter4-model", "rotation-ideal-driver", "imu-sensing"})
    CHECK(code_of([&] { rig::sim::load_scenario(name); }) == Exit::ok);
  // the former name reads the chapter 4 model's scenario
  CHECK(rig::sim::load_scenario("rotation-ideal-driver").name == "chapter4-model");
  CHECK_FALSE(rig::sim::load_scenario("rotation-ideal-driver").driver_min_speed);
}

TEST_CASE("a physics step that does not divide the control period is a usage error") {
  rig::sim::RunOptions o;
  o.dt_s = 3e-3;
  CHECK(code_of([&] { rig::test::run_sim(rig::test::thesis_gains(), rig::test::hold_zero(1), rig::sim::Scenario{}, o); }) == Exit::usage);
  // so small that the steps of a period would not count in an integer
  o.dt_s = 1e-300;
  CHECK(code_of([&] { rig::test::run_sim(rig::test::thesis_gains(), rig::test::hold_zero(1), rig::sim::Scenario{}, o); }) == Exit::usage);
}

// 1e-6: Octave's lqr is that far off on the weakly weighted heading integral (-3.47e-5)
TEST_CASE("lqi-gains' designs match the Octave lqr fixtures the tests were first written against") {
  const struct {
    rigfw::LqiGains<double> designed;
    const char* fixture;
  } pairs[] = {{rig::test::thesis_gains(), "thesis_gains.json"}, {rig::test::table71_gains(), "table71_gains.json"}};
  for (const auto& p : pairs) {
    CAPTURE(p.fixture);
    const auto octave = rig::sim::load_gains(rig::test::fixture(p.fixture), 0.01);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 6; ++c) CHECK(p.designed.K_state[r][c] == doctest::Approx(octave.K_state[r][c]).epsilon(1e-6).scale(1e-12));
      for (int c = 0; c < 3; ++c) CHECK(p.designed.K_integral[r][c] == doctest::Approx(octave.K_integral[r][c]).epsilon(1e-6).scale(1e-12));
    }
  }
}

TEST_CASE("scenario: a duplicate or unknown key is refused at the key's line:col") {
  std::string msg;
  const auto sc = [](const std::string& text) { rig::sim::parse_scenario(text, "s.json"); };
  CHECK(code_of([&] { sc("{\"schema\": \"rig.scenario/1\",\n \"events\": [{\"type\": \"torque\", \"t\": 1, \"t\": 2}]}"); }, &msg) == Exit::data);
  CHECK(msg == "sim-run: s.json:2:40: /events/0: duplicate key \"t\": it was given at 2:32 already");
  CHECK(code_of([&] { sc("{\"schema\": \"rig.scenario/1\",\n \"events\": [{\"type\": \"torque\", \"t\": 1, \"torque_nm\": 2}]}"); }, &msg) == Exit::data);
  CHECK(msg == "sim-run: s.json:2:40: /events/0: unknown key \"torque_nm\": did you mean \"torque_Nm\"? expected one of type, t, "
               "duration_s, torque_Nm");
  // notes stand anywhere
  CHECK(code_of([&] { sc(R"({"schema":"rig.scenario/1","note":"n","surface":{"note":"n"},"events":[{"type":"torque","note":"n"}]})"); }) == Exit::ok);
}

TEST_CASE("the Airsat model: its own schema (or the former rig.model/1), every section's keys checked") {
  namespace fs = std::filesystem;
  std::ifstream in(rig::io::find_data("airsat", rig::io::DataKind::model).string());
  const std::string shipped((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path dir = fs::temp_directory_path() / "rig-airsat-model-test";
  fs::create_directories(dir);
  const auto load = [&](const std::string& text, std::string* message) {
    std::ofstream(dir / "m.json") << text;
    return code_of([&] { (void)rig::sim::load_airsat_model((dir / "m.json").string()); }, message);
  };
  const auto edited = [&](const std::string& from, const std::string& to) {
    std::string t = shipped;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  std::string msg;
  CHECK(load(shipped, &msg) == Exit::ok);
  CHECK(load(edited("rig.airsat-model/1", "rig.model/1"), &msg) == Exit::ok);
  CHECK(load(edited("rig.airsat-model/1", "rig.wheel-leg-model/1"), &msg) == Exit::data);
  CHECK(msg.find("expected \"rig.airsat-model/1\" or \"rig.model/1\"") != std::string::npos);
  // a misspelt key, a whole misspelt section, a key given twice: each at its line:col
  const auto line_col = [&](const std::string& key) {
    const auto at = shipped.find(key);
    return fmt::format("m.json:{}:{}:", 1 + std::count(shipped.begin(), shipped.begin() + static_cast<long>(at), '\n'),
                       at - shipped.rfind('\n', at));
  };
  CHECK(load(edited("\"gamma\"", "\"gama\""), &msg) == Exit::data);
  CHECK(msg.find(line_col("\"gamma\"") + " /thruster: unknown key \"gama\": did you mean \"gamma\"?") != std::string::npos);
  CHECK(load(edited("\"tracker\"", "\"trackers\""), &msg) == Exit::data);
  CHECK(msg.find(line_col("\"tracker\"") + " /: unknown key \"trackers\": did you mean \"tracker\"?") != std::string::npos);
  CHECK(load(edited("\"gamma\"", "\"gas_temperature_K\": 300, \"gamma\""), &msg) == Exit::data);
  CHECK(msg.find(" /thruster: duplicate key \"gas_temperature_K\"") != std::string::npos);
  fs::remove_all(dir);
}
