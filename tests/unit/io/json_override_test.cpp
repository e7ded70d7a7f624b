#include <doctest/doctest.h>

#include <functional>
#include <string>

#include "rig/io/json.hpp"
#include "rig/io/json_override.hpp"
#include "support/error_outcome.hpp"

using rig::Error;
using rig::Exit;
using rig::test::outcome;
namespace io = rig::io;

namespace {

io::Json scenario() {
  return io::Json::parse(R"({"schema": "rig.scenario/1", "name": "s", "note": "a comment",
    "board": {"cutoff": false}, "sensing": {"attitude": "ideal"}, "optional": null,
    "events": [{"type": "torque", "t": 20, "torque_Nm": 0.05, "f_world_N": [0, 60]}]})");
}

} // namespace

TEST_CASE("override_value: a dotted path of names and indices, the value read as the type there") {
  io::Json j = scenario();
  CHECK(io::override_value(j, "events.0.torque_Nm", "0.07", "--set", "scenario") == 0.07);
  CHECK(j["events"][0]["torque_Nm"] == 0.07);
  CHECK(io::override_value(j, "events.0.t", "3", "--set", "scenario") == 3);
  CHECK(io::override_value(j, "board.cutoff", "true", "--set", "scenario") == true);
  // a string takes the text as it is, quotes and all
  CHECK(io::override_value(j, "sensing.attitude", "imu", "--set", "scenario") == "imu");
  CHECK(j["sensing"]["attitude"] == "imu");
  // an array: a JSON array, its length the reader's to check
  CHECK(io::override_value(j, "events.0.f_world_N", "[0, 30, 1]", "--set", "scenario").size() == 3);
  CHECK(io::override_value(j, "events.0.f_world_N.1", "-5", "--set", "scenario") == -5);
  // null: any JSON value, else the text
  CHECK(io::override_value(j, "optional", "2.5", "--set", "scenario") == 2.5);
  io::Json k = scenario();
  CHECK(io::override_value(k, "optional", "word", "--set", "scenario") == "word");
  // the rest of the document is as it was
  CHECK(j["name"] == "s");
  CHECK(j["events"][0]["type"] == "torque");
}

TEST_CASE("override_value: a path that is not there, an object, or a value of another type is a usage error naming it") {
  io::Json j = scenario();
  const io::Json before = j;
  const auto set = [&](const char* path, const char* text) { return outcome([&] { io::override_value(j, path, text, "--set X", "scenario"); }); };
  CHECK(set("event.x", "1") ==
        std::pair{Exit::usage, std::string("--set X: scenario has no member \"event\": its members are board, events, name, optional, sensing")});
  CHECK(set("events.1.t", "1") == std::pair{Exit::usage, std::string("--set X: scenario.events is an array of 1: expected an index 0 to 0, got \"1\"")});
  CHECK(set("events.first.t", "1").first == Exit::usage);
  CHECK(set("events.0", "1") ==
        std::pair{Exit::usage, std::string("--set X: scenario.events.0 is an object: expected a path to one of its members: f_world_N, t, torque_Nm, type")});
  CHECK(set("events.0.t.x", "1") == std::pair{Exit::usage, std::string("--set X: scenario.events.0.t is a number, which has no member \"x\"")});
  CHECK(set("events.0.t", "soon") ==
        std::pair{Exit::usage, std::string("--set X: scenario.events.0.t is a number (20): expected a number, got \"soon\"")});
  CHECK(set("events.0.t", "\"20\"").first == Exit::usage);
  CHECK(set("board.cutoff", "1") ==
        std::pair{Exit::usage, std::string("--set X: scenario.board.cutoff is a boolean (false): expected true or false, got \"1\"")});
  CHECK(set("events.0.f_world_N", "0,30").first == Exit::usage);
  CHECK(set("events..t", "1").first == Exit::usage);
  CHECK(set("", "1").first == Exit::usage);
  // nothing changed by a refused override
  CHECK(j == before);
}
