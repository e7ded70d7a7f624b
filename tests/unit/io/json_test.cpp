#include <doctest/doctest.h>

#include <cmath>
#include <sstream>

#include "rig/io/json.hpp"
#include "rig/io/json_writer.hpp"

using rig::Error;
using rig::Exit;
namespace io = rig::io;

namespace {
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.diagnostic("prog");
  }
  return {};
}
} // namespace

TEST_CASE("json: syntax errors carry line and column") {
  const std::string d = error_of([] { io::parse_json("{\n  \"a\": 1,\n  \"b\" 2\n}\n", "doc.json"); });
  CHECK(d.rfind("prog: doc.json:3:7: invalid JSON: syntax error", 0) == 0);
}

TEST_CASE("json: schema and matrices checked with their paths") {
  const auto doc = io::parse_json(R"({"schema":"rig.test/1","A":[[1,2],[3,4]],"v":[1,2,3],"s":5,"bad":[[1],[2,3]]})", "m.json");
  io::require_schema(doc, "rig.test/1");
  CHECK(error_of([&] { io::require_schema(doc, "rig.other/1"); }) == "prog: m.json: schema is \"rig.test/1\": expected \"rig.other/1\"");
  const io::Node root = doc.root();
  const Eigen::MatrixXd A = root.at("A").matrix(2, 2);
  CHECK(A(1, 0) == 3.0);
  CHECK(root.at("s").matrix()(0, 0) == 5.0);
  CHECK(root.at("v").vector(3)(2) == 3.0);
  CHECK(error_of([&] { (void)root.at("A").matrix(3, 2); }) == "prog: m.json:1:28: /A: expected 3 rows of 2 numbers, got 2 rows");
  CHECK(error_of([&] { (void)root.at("bad").matrix(); }) == "prog: m.json:1:71: /bad/1: expected a row of 1 numbers, got an array of 2");
  CHECK(error_of([&] { (void)root.at("Q"); }) == "prog: m.json:1:1: /: missing member \"Q\"");
  CHECK(error_of([&] { (void)root.at("v").vector(2); }) == "prog: m.json:1:46: /v: expected 2 numbers, got 3");
  CHECK(error_of([&] { (void)root.at("A")[0][1].positive(); }).empty());
  CHECK(error_of([&] { (void)root.at("s").in_range(0, 4); }) == "prog: m.json:1:58: /s is 5: expected a value in [0, 4]");
  CHECK(error_of([&] { (void)root.at("v").string(); }) == "prog: m.json:1:46: /v: expected a string, got an array of 3");
}

TEST_CASE("json: a missing file exits 66") {
  try {
    io::load_json("/nonexistent/x.json");
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.code() == Exit::no_input);
  }
}

TEST_CASE("json: matrices round trip") {
  Eigen::MatrixXd m(2, 3);
  m << 1, 2, 3, 4, 5, 6.5;
  std::ostringstream out;
  io::write_json(out, io::rows_json(m));
  const auto doc = io::parse_json(out.str(), "x");
  CHECK(doc.root().matrix() == m);
}

TEST_CASE("json: a number out of double range is a data error") {
  try {
    io::parse_json(R"({"a": 1e999})", "big.json");
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.code() == Exit::data);
    CHECK(e.diagnostic("prog") == "prog: big.json:1:7: a number is out of the range of a double: 1e999");
  }
}

TEST_CASE("json: a result with a non-finite number is refused, not written as null") {
  std::ostringstream out;
  io::OrderedJson doc = {{"schema", "x/1"}, {"K", {{1.0, std::nan("")}}}};
  try {
    io::write_json(out, doc);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.code() == Exit::failed);
    CHECK(e.message() == "the result holds a non-finite number at /K/0/1; nothing was written");
  }
  CHECK(out.str().empty());
}

TEST_CASE("json: a duplicate key is refused where it is given again, at any depth") {
  CHECK(error_of([] { io::parse_json("{\"a\": 1,\n \"a\": 2}", "d.json"); }) ==
        "prog: d.json:2:2: /: duplicate key \"a\": it was given at 1:2 already");
  CHECK(error_of([] { io::parse_json(R"({"x": [1, {"k": 1, "j": 2, "k": 3}]})", "d.json"); }) ==
        "prog: d.json:1:28: /x/1: duplicate key \"k\": it was given at 1:12 already");
  // escapes are compared as the text they stand for
  CHECK(error_of([] { io::parse_json(R"({"\u0041": 1, "A": 2})", "d.json"); }).find("duplicate key \"A\"") != std::string::npos);
  // the same key in two objects is no duplicate
  CHECK(error_of([] { io::parse_json(R"({"a": {"k": 1}, "b": {"k": 2}})", "d.json"); }).empty());
}

TEST_CASE("json: an unknown key is refused at its line:col, with the nearest known key") {
  const auto doc = io::parse_json("{\"schema\": \"x/1\",\n  \"weights\": {\"Q\": 1, \"integrat\": 2, \"note\": \"a comment\"}}", "u.json");
  const io::Node w = doc.root().keys({"weights"}).at("weights");
  CHECK(error_of([&] { w.keys({"Q", "R", "integrate"}); }) ==
        "prog: u.json:2:23: /weights: unknown key \"integrat\": did you mean \"integrate\"? expected one of Q, R, integrate");
  // nothing near: no guess
  CHECK(error_of([&] { w.keys({"Q", "max_inputs"}); }) ==
        "prog: u.json:2:23: /weights: unknown key \"integrat\": expected one of Q, max_inputs");
  CHECK(error_of([&] { w.keys({"Q", "integrat"}); }).empty());
}

TEST_CASE("json: nodes read optional members, strings, booleans and items with their paths") {
  const auto doc = io::parse_json(R"({"n": "joint", "on": true, "xs": [{"v": 1}, {"v": -2}], "names": ["a", 3]})", "o.json");
  const io::Node r = doc.root();
  CHECK(r.optional<std::string>("n", "") == "joint");
  CHECK(r.optional("missing", 2.5) == 2.5);
  CHECK(r.optional("on", false));
  CHECK(error_of([&] { (void)r.optional("n", 1.0); }) == "prog: o.json:1:7: /n: expected a number, got a string");
  const auto xs = r.at("xs").items(2, "points");
  CHECK(xs[1].at("v").number() == -2);
  CHECK(error_of([&] { (void)xs[1].at("v").positive(); }) == "prog: o.json:1:51: /xs/1/v is -2: expected a positive number");
  CHECK(error_of([&] { (void)r.at("xs").items(3, "points"); }) == "prog: o.json:1:34: /xs: expected 3 points, got 2");
  CHECK(error_of([&] { (void)r.at("names").strings(); }) == "prog: o.json:1:72: /names/1: expected a string, got a number");
  CHECK(xs[1].where().str() == "o.json:1:45");
  const auto members = r.members();
  REQUIRE(members.size() == 4);
  CHECK(members[0].first == "n"); // the text's order, not the alphabet's
  CHECK(members[3].first == "names");
}

TEST_CASE("json: a bare problem may leave the schema out; a wrong one is refused") {
  CHECK(io::accept_schema(io::parse_json(R"({"A": 1})", "p"), {"rig.riccati/1"}, true) == "rig.riccati/1");
  CHECK(error_of([] { (void)io::accept_schema(io::parse_json(R"({"A": 1})", "p"), {"rig.riccati/1"}); }) ==
        "prog: p: no \"schema\" member: expected \"schema\": \"rig.riccati/1\"");
  CHECK(error_of([] { (void)io::accept_schema(io::parse_json(R"({"schema": "rig.lti/1"})", "p"), {"rig.riccati/1"}, true); }) ==
        "prog: p: schema is \"rig.lti/1\": expected \"rig.riccati/1\"");
  CHECK(error_of([] { (void)io::accept_schema(io::parse_json(R"({"schema": "x"})", "p"), {"a/1", "b/1", "c/1"}); }) ==
        "prog: p: schema is \"x\": expected \"a/1\", \"b/1\" or \"c/1\"");
}

TEST_CASE("json writer: matrices one row per line, or every item on its own line") {
  io::OrderedJson doc;
  doc["schema"] = "x/1";
  doc["K"] = io::rows_json(Eigen::MatrixXd::Identity(2, 2));
  doc["e"] = io::OrderedJson::array();
  doc["o"] = io::OrderedJson::object();
  std::ostringstream rows, expanded;
  io::write_json(rows, doc);
  CHECK(rows.str() == "{\n  \"schema\": \"x/1\",\n  \"K\": [\n    [ 1.0, 0.0 ],\n    [ 0.0, 1.0 ]\n  ],\n  \"e\": [],\n  \"o\": {}\n}\n");
  io::write_json(expanded, doc, io::JsonLayout::expanded);
  CHECK(expanded.str() == doc.dump(2) + "\n");
  CHECK(io::round_digits(2.0 / 3.0, 3) == 0.667);
  CHECK(io::round_digits(2.0 / 3.0, 0) == 2.0 / 3.0);
}

TEST_CASE("a byte-order mark takes no column in a syntax error's place") {
  const auto where = [](const std::string& text) {
    try {
      (void)rig::io::parse_json(text, "d.json");
    } catch (const rig::Error& e) {
      return e.diagnostic("t");
    }
    return std::string("accepted");
  };
  CHECK(where("{\"A\": 1 x}").find("d.json:1:9:") != std::string::npos);
  CHECK(where("\xEF\xBB\xBF{\"A\": 1 x}").find("d.json:1:9:") != std::string::npos);
}
