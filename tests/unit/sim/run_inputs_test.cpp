#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <stdlib.h>

#include "rig/sim/run_inputs.hpp"
#include "support/error_outcome.hpp"

using rig::Error;
using rig::Exit;
using rig::test::outcome;
namespace io = rig::io;
namespace fs = std::filesystem;
using rig::sim::RunInputs;

namespace {

// a document written to a file in a temporary folder of its own, removed with it
struct TempDoc {
  fs::path dir, path;
  explicit TempDoc(const std::string& text) {
    char tmpl[] = "/tmp/rig-run-inputs-XXXXXX";
    dir = ::mkdtemp(tmpl);
    path = dir / "doc.json";
    std::ofstream(path) << text;
  }
  ~TempDoc() { fs::remove_all(dir); }
};

const io::Provenance sim_run{"sim-run", {"airsat", "--seed", "4"}};

} // namespace

TEST_CASE("sha256_hex: the digests of FIPS 180-4's examples") {
  CHECK(rig::sim::sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(rig::sim::sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST_CASE("--set: DOCUMENT.PATH=VALUE, each path once, of a document the plant reads") {
  const auto o = rig::sim::parse_override("scenario.events.0.torque_Nm=0.07=x");
  CHECK(o.document == "scenario");
  CHECK(o.path == "events.0.torque_Nm");
  CHECK(o.text == "0.07=x");
  for (const char* bad : {"model", "model=1", ".x=1", "model.=1", "x=model.y"})
    CHECK(outcome([&] { (void)rig::sim::parse_override(bad); }).first == Exit::usage);
  CHECK(outcome([] { RunInputs(sim_run, {"scenario.x=1"}, {"model"}); }) ==
        std::pair{Exit::usage, std::string("--set scenario.x=1: this plant has no document \"scenario\": expected model.PATH")});
  CHECK(outcome([] { RunInputs(sim_run, {"model.a=1", "model.a=2"}, {"model"}); }).first == Exit::usage);
  // a --set of a document that was not given
  RunInputs none(sim_run, {"scenario.a=1"}, {"model", "scenario"});
  CHECK(outcome([&] { none.none("scenario"); }).first == Exit::usage);
}

TEST_CASE("RunInputs: the document as read is hashed, the overrides applied, and both recorded") {
  const std::string text = R"({"schema": "rig.test/1", "a": {"b": 1, "c": [1, 2]}, "name": "m"})";
  const TempDoc file(text);
  RunInputs inputs(sim_run, {"model.a.b=2.5", "model.a.c.1=7"}, {"model", "scenario"});
  inputs.seed(4);
  const io::Document doc = inputs.load("model", "my-model", file.path);
  CHECK(doc.json["a"]["b"] == 2.5);
  CHECK(doc.json["a"]["c"][1] == 7);
  inputs.none("scenario");
  const io::Json j = inputs.json();
  CHECK(j["program"] == "sim-run");
  CHECK(j["arguments"] == io::Json({"airsat", "--seed", "4"}));
  CHECK(j["seed"] == 4);
  CHECK(j["model"]["name"] == "my-model");
  CHECK(j["model"]["sha256"] == rig::sim::sha256_hex(text)); // the bytes read, not the document changed
  CHECK(j["scenario"].is_null());
  CHECK(j["set"] == io::Json({{"model.a.b", 2.5}, {"model.a.c.1", 7}}));
  CHECK(j["version"].is_string());
}

TEST_CASE("RunInputs::read: a value the reader refuses is the --set's usage error when the --set gave it") {
  const TempDoc file(R"({"a": {"b": 1}, "c": 1})");
  const auto reader = [](const io::Document& d) {
    const io::Node root = d.root();
    (void)root.at("a").at("b").in_range(0, 2);
    (void)root.at("c").in_range(0, 2);
    return 0;
  };
  const auto run = [&](std::vector<std::string> set) {
    return outcome([&] {
      RunInputs inputs(sim_run, set, {"model"});
      (void)inputs.read("model", "m", file.path, reader);
    });
  };
  CHECK(run({}).first == Exit::ok);
  CHECK(run({"model.a.b=3"}) == std::pair{Exit::usage, std::string("--set model.a.b=3: /a/b is 3: expected a value in [0, 2]")});
  // the file's own bad value stays a data error of the file
  const TempDoc bad(R"({"a": {"b": 1}, "c": 5})");
  CHECK(outcome([&] {
          RunInputs inputs(sim_run, {"model.a.b=1.5"}, {"model"});
          (void)inputs.read("model", "m", bad.path, reader);
        }).first == Exit::data);
}
