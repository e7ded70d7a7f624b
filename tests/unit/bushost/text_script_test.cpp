// Reading scripts: every step kind, comments and blank lines, and each malformed line refused at
// its line and column.
#include <doctest/doctest.h>

#include <sstream>

#include "rig/bus/text_script.hpp"
#include "rig/io/error.hpp"

using namespace rig::bus;

namespace {

Script parse(const std::string& text) {
  std::istringstream in(text);
  return read_script(in, "s.txt");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::data);
    return e.diagnostic("bus-send");
  }
  return "";
}

} // namespace

TEST_CASE("every step kind, with comments, blank lines and CRLF ends") {
  const Script s = parse("# a run\nstart\r\n\n  wait 0.5  # settle\nexpect state running within 4\nexpect speed 1.5 +-0.25\nstate\n");
  REQUIRE(s.steps.size() == 5);
  CHECK(s.steps[0].kind == ScriptStep::Kind::command);
  CHECK(s.steps[0].command == "start");
  CHECK(s.steps[0].line == 2);
  CHECK(s.steps[1].kind == ScriptStep::Kind::wait);
  CHECK(s.steps[1].wait_s == 0.5);
  CHECK(s.steps[1].text == "wait 0.5");
  CHECK(s.steps[1].line == 4);
  CHECK(s.steps[2].kind == ScriptStep::Kind::expect);
  CHECK(s.steps[2].field == "state");
  CHECK(s.steps[2].value == "running");
  CHECK(s.steps[2].within_s == 4.0);
  CHECK(s.steps[3].tolerance == 0.25);
  CHECK_FALSE(s.steps[3].within_s.has_value());
  CHECK(s.steps[4].command == "state");
}

TEST_CASE("a carriage return anywhere is a blank: no word holds one, and a step reads back from its text") {
  // found by fuzz/bus_script.cpp (its corpus keeps the input): a CR inside a value was kept in it
  CHECK(error_of("expect x_m 5.2++-0.0\r)reset\r\r\n") == "bus-send: s.txt:1:22: unexpected ')reset': expect takes FIELD VALUE [±TOL] [within S]");
  const Script s = parse("expect state\ridle\r\r\n");
  REQUIRE(s.steps.size() == 1);
  CHECK(s.steps[0].field == "state");
  CHECK(s.steps[0].value == "idle");
  CHECK(s.steps[0].text == "expect state\ridle");
  CHECK(parse(s.steps[0].text + "\n").steps[0].value == "idle");
}

TEST_CASE("the tolerance ±0 on a word is refused: a tolerance needs a number") {
  CHECK(error_of("expect state running ±0 within 4\n") == "bus-send: s.txt:1:14: value is 'running': a tolerance needs a number");
}

TEST_CASE("malformed lines: the line, the column and what was expected") {
  CHECK(error_of("start\nlaunch\n") ==
        "bus-send: s.txt:2:1: unknown step 'launch': expected start, stop, reset, state, wait or expect, or a board command (ping, param, ...)");
  CHECK(error_of("wait\n") == "bus-send: s.txt:1:5: missing wait's seconds (a number >= 0)");
  CHECK(error_of("wait soon\n") == "bus-send: s.txt:1:6: wait's seconds is 'soon': expected a number >= 0");
  CHECK(error_of("wait 1e9\n") == "bus-send: s.txt:1:6: wait 1000000000 s: at most 3600 s");
  CHECK(error_of("wait 1 2\n") == "bus-send: s.txt:1:8: unexpected '2': wait takes one number of seconds");
  CHECK(error_of("  expect state\n") == "bus-send: s.txt:1:15: expect takes FIELD VALUE [±TOL] [within S]");
  CHECK(error_of("expect v 1 ±x\n") == "bus-send: s.txt:1:12: tolerance is '±x': expected ±TOL with TOL a number >= 0");
  CHECK(error_of("expect v 1 within\n") == "bus-send: s.txt:1:18: missing within's seconds (a number >= 0)");
  CHECK(error_of("expect v 1 within 2 more\n") == "bus-send: s.txt:1:21: unexpected 'more': expect takes FIELD VALUE [±TOL] [within S]");
  // reset with an argument is a board command: its board must be one
  CHECK(error_of("reset now\n") ==
        "bus-send: s.txt:1:7: 'now' names no board: expected main or leg<0-3>.joint<0-2>, or a pattern of them with * and ? (leg*.joint0)");
}
