#include <doctest/doctest.h>

#include <functional>
#include <sstream>
#include <string>

#include "rig/sim/summarize.hpp"
#include "support/error_outcome.hpp"

using rig::Error;
using rig::Exit;
using rig::test::outcome;
namespace io = rig::io;
using rig::sim::sweep_table;

namespace {

// a summary of plant p with seed s, one --set and its figures
io::Document summary(const std::string& name, int seed, double torque, const std::string& settle = "1.5", const std::string& plant = "airsat") {
  return io::parse_json(R"({"schema": "rig.sim-summary/1", "plant": ")" + plant + R"(",
    "inputs": {"program": "sim-run", "version": "0", "arguments": [], "seed": )" + std::to_string(seed) + R"(,
               "model": {"name": "airsat", "sha256": "00"}, "scenario": null, "set": {"scenario.events.0.torque_Nm": )" +
                            std::to_string(torque) + R"(}},
    "final_state": "idle", "gas": {"used_kg": 0.25, "time_left_s": 10}, "settle_time_s": )" + settle + R"(,
    "stopped": false, "faults": [1, 2]})", name);
}

} // namespace

TEST_CASE("sweep_table: the varied inputs, then the results' numbers by dotted name, a row per summary in order") {
  const auto t = sweep_table({summary("a.json", 2, 0.5), summary("b.json", 1, 0.25)});
  CHECK(t.columns == std::vector<std::string>{"seed", "scenario.events.0.torque_Nm", "gas.time_left_s", "gas.used_kg", "settle_time_s", "stopped"});
  REQUIRE(t.rows.size() == 2);
  CHECK(t.rows[0] == std::vector<double>{2, 0.5, 10, 0.25, 1.5, 0});
  CHECK(t.rows[1][0] == 1);
  CHECK(t.rows[1][1] == 0.25);
  CHECK(t.notes.empty());
}

TEST_CASE("sweep_table: a result null in some summary is left out, with a note") {
  const auto t = sweep_table({summary("a.json", 1, 0.5), summary("b.json", 2, 0.5, "null")});
  CHECK(t.columns == std::vector<std::string>{"seed", "scenario.events.0.torque_Nm", "gas.time_left_s", "gas.used_kg", "stopped"});
  CHECK(t.notes == std::vector<std::string>{"settle_time_s: null in some summary (no value), left out"});
}

TEST_CASE("sweep_table: summaries of another plant, without inputs or with other inputs are refused naming the file") {
  CHECK(outcome([] { (void)sweep_table({summary("a.json", 1, 0.5), summary("b.json", 1, 0.5, "1", "joint")}); }) ==
        std::pair{Exit::data, std::string("a summary of schema rig.sim-summary/1 and plant joint: expected one sweep's summaries, all "
                                          "rig.sim-summary/1 of plant airsat as a.json is")});
  const io::Document no_inputs = io::parse_json(R"({"schema": "rig.sim-summary/1", "plant": "airsat", "x": 1})", "old.json");
  CHECK(outcome([&] { (void)sweep_table({no_inputs}); }).first == Exit::data);
  const io::Document other_set = io::parse_json(
      R"({"schema": "rig.sim-summary/1", "plant": "airsat", "inputs": {"seed": 1, "set": {}}, "final_state": "idle",
          "gas": {"used_kg": 0.25, "time_left_s": 10}, "settle_time_s": 1, "stopped": false})", "c.json");
  CHECK(outcome([&] { (void)sweep_table({summary("a.json", 1, 0.5), other_set}); }) ==
        std::pair{Exit::data, std::string("its varied inputs are seed: expected those of a.json: seed, scenario.events.0.torque_Nm")});
  const io::Document string_set = io::parse_json(
      R"({"schema": "rig.sim-summary/1", "plant": "airsat", "inputs": {"set": {"scenario.sensing.attitude": "imu"}}})", "d.json");
  CHECK(outcome([&] { (void)sweep_table({string_set}); }).first == Exit::data);
}

TEST_CASE("sim_run_summarize: the table as CSV after the provenance line; no summary is a usage error") {
  std::istringstream in;
  std::ostringstream out, err;
  const io::Streams streams{in, out, err, io::Provenance{"sim-run", {"summarize"}}};
  CHECK(outcome([&] { rig::sim::sim_run_summarize({}, streams); }).first == Exit::usage);
  CHECK(outcome([&] { rig::sim::sim_run_summarize({{"/no/such/summary.json"}}, streams); }).first == Exit::no_input);
  CHECK(out.str().empty());
}
