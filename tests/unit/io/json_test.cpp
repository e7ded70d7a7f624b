#include <doctest/doctest.h>

#include <cmath>
#include <sstream>

#include "rig/io/json.hpp"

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
  const Eigen::MatrixXd A = io::matrix(doc, io::member(doc, doc.json, "A", ""), "/A", 2, 2);
  CHECK(A(1, 0) == 3.0);
  CHECK(io::matrix(doc, doc.json["s"], "/s")(0, 0) == 5.0);
  CHECK(io::vector(doc, doc.json["v"], "/v", 3)(2) == 3.0);
  CHECK(error_of([&] { io::matrix(doc, doc.json["A"], "/A", 3, 2); }) == "prog: m.json: /A: expected 3 rows of 2 numbers, got 2 rows");
  CHECK(error_of([&] { io::matrix(doc, doc.json["bad"], "/bad"); }) == "prog: m.json: /bad/1: expected a row of 1 numbers, got an array of 2");
  CHECK(error_of([&] { io::member(doc, doc.json, "Q", ""); }) == "prog: m.json: /: missing member \"Q\"");
  CHECK(error_of([&] { io::vector(doc, doc.json["v"], "/v", 2); }) == "prog: m.json: /v: expected 2 numbers, got 3");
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
  const auto doc = io::parse_json(io::to_json(m).dump(), "x");
  CHECK(io::matrix(doc, doc.json, "") == m);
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
  io::Json doc = {{"schema", "x/1"}, {"K", {{1.0, std::nan("")}}}};
  try {
    io::write_json(out, doc);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.code() == Exit::failed);
    CHECK(e.message() == "the result holds a non-finite number at /K/0/1; nothing was written");
  }
  CHECK(out.str().empty());
}
