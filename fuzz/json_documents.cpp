// Every JSON document the programs read, on any text: parsed as io::parse_json parses a file,
// then handed to the reader its "schema" names (a document without one as the bare problems
// lqi-gains care, dare and c2d accept):
//   rig.design/1 (control::read_design)    rig.gains/1 (control::read_gains, sim::read_gains)
//   rig.riccati/1 (lqi-gains care, dare)    rig.lti/1 (control::read_lti, lqi-gains c2d)
//   rig.airsat-model/1, rig.joint-model/1 (control::load_plant; sim::load_airsat_model)
//   rig.joint-rig/1 (sim::load_joint_model) rig.wheel-leg-model/1, rig.model/1 (sim, kin)
//   rig.scenario/1 (sim::parse_scenario)    rig.wheel-leg-scenario/1 (sim::load_wheel_leg_scenario)
// The readers that take only a path are given a scratch file with the text.
// Invariants: a refusal is a rig::Error (a documented exit status, a message) and nothing else;
// a parsed document writes out and parses back to the same JSON value.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "fuzz_check.hpp"
#include "rig/control/commands.hpp"
#include "rig/control/design.hpp"
#include "rig/control/plant.hpp"
#include "rig/io/error.hpp"
#include "rig/io/json.hpp"
#include "rig/kin/model.hpp"
#include "rig/sim/airsat_model.hpp"
#include "rig/sim/gains.hpp"
#include "rig/sim/joint_model.hpp"
#include "rig/sim/scenario.hpp"
#include "rig/sim/wheel_leg_model.hpp"
#include "rig/sim/wheel_leg_scenario.hpp"

namespace {

// a refusal must be one of rig's errors, with a documented status and a message
template <class F>
void reader(F&& read) {
  try {
    read();
  } catch (const rig::Error& e) {
    const int code = static_cast<int>(e.code());
    FUZZ_CHECK((code == 1 || code == 2 || code == 65 || code == 66 || code == 74) && !e.message().empty());
  }
}

// the scratch file the path-only readers are given (one per process)
const std::string& scratch_path() {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("rig-fuzz-json-" + std::to_string(::getpid()) + ".json")).string();
  return path;
}

const std::string& as_file(const std::string& text) {
  std::ofstream out(scratch_path(), std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  FUZZ_CHECK(static_cast<bool>(out));
  return scratch_path();
}

// an lqi-gains subcommand with the text as its standard input
template <class Job, class Options>
void run_job(Job job, const Options& options, const std::string& text) {
  std::istringstream in(text);
  std::ostringstream out, err;
  const rig::io::Streams streams{in, out, err, rig::io::Provenance{"lqi-gains", {}}};
  reader([&] { FUZZ_CHECK(job(options, streams) == 0); });
}

// c2d's options: the document's own dt, else --dt 0.1
rig::control::C2dOptions c2d_options(const rig::io::Document& doc) {
  rig::control::C2dOptions o;
  if (!(doc.json.is_object() && doc.json.contains("dt"))) o.dt_s = 0.1;
  return o;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t n) {
  const std::string text(reinterpret_cast<const char*>(data), n);
  rig::io::Document doc;
  try {
    doc = rig::io::parse_json(text, "fuzz.json");
  } catch (const rig::Error& e) {
    FUZZ_CHECK(e.code() == rig::Exit::data && e.where().file == "fuzz.json");
    return 0;
  }
  // written out and parsed back: the same value
  const rig::io::Document again = rig::io::parse_json(doc.json.dump(), "fuzz.json");
  FUZZ_CHECK(again.json == doc.json);

  const std::string schema =
      doc.json.is_object() && doc.json.contains("schema") && doc.json["schema"].is_string() ? doc.json["schema"].get<std::string>() : "";
  if (schema == "rig.design/1") {
    reader([&] { (void)rig::control::read_design(doc); });
  } else if (schema == "rig.gains/1") {
    reader([&] { (void)rig::control::read_gains(doc); });
    reader([&] { (void)rig::sim::read_gains(doc, 0.01); });
  } else if (schema.empty() || schema == "rig.riccati/1") {
    rig::control::RiccatiOptions o;
    run_job(rig::control::lqi_gains_care, o, text);
    run_job(rig::control::lqi_gains_dare, o, text);
    if (schema.empty()) run_job(rig::control::lqi_gains_c2d, c2d_options(doc), text);
  } else if (schema == "rig.lti/1") {
    reader([&] { (void)rig::control::read_lti(doc.root()); });
    run_job(rig::control::lqi_gains_c2d, c2d_options(doc), text);
  } else if (schema == "rig.airsat-model/1" || schema == "rig.joint-model/1") {
    const std::string& path = as_file(text);
    reader([&] { (void)rig::control::load_plant(path); });
    if (schema == "rig.airsat-model/1") reader([&] { (void)rig::sim::load_airsat_model(path); });
  } else if (schema == "rig.joint-rig/1") {
    reader([&] { (void)rig::sim::load_joint_model(as_file(text)); });
  } else if (schema == "rig.wheel-leg-model/1" || schema == "rig.model/1") {
    reader([&] { (void)rig::sim::parse_wheel_leg_model(doc); });
    reader([&] { (void)rig::kin::parse_model(doc); });
    if (schema == "rig.model/1") {
      const std::string& path = as_file(text);
      reader([&] { (void)rig::control::load_plant(path); });
      reader([&] { (void)rig::sim::load_airsat_model(path); });
    }
  } else if (schema == "rig.scenario/1") {
    reader([&] { (void)rig::sim::parse_scenario(text, "fuzz.json"); });
  } else if (schema == "rig.wheel-leg-scenario/1") {
    reader([&] { (void)rig::sim::load_wheel_leg_scenario(as_file(text)); });
  }
  return 0;
}
