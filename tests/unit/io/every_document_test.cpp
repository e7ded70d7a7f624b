// Every kind of JSON document rig reads refuses a key given twice and a key it does not know, at
// the key's line:col (doc/design.md, Data contracts). One table, one loader per document shape,
// each fed its shipped (or freshly written) document with one line added. Suite (CI): fast.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <string>
#include <unistd.h>

#include "rig/control/commands.hpp"
#include "rig/control/plant.hpp"
#include "rig/io/data.hpp"
#include "rig/io/error.hpp"
#include "rig/kin/model.hpp"
#include "rig/sim/airsat_model.hpp"
#include "rig/sim/gains.hpp"
#include "rig/sim/joint_model.hpp"
#include "rig/sim/scenario.hpp"

namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// gains as lqi-gains writes them
std::string written_gains() {
  std::istringstream in;
  std::ostringstream out, err;
  rig::control::DesignOptions o;
  o.document = "airsat-lqi";
  REQUIRE(rig::control::lqi_gains_design(o, rig::io::Streams{in, out, err, {"lqi-gains", {"design", "airsat-lqi"}}}) == 0);
  return out.str();
}

// a document and the loader that reads it from a file
struct Kind {
  std::string what;
  std::string text;      //!< a valid document
  const char* repeated;  //!< a top-level key of it, given once
  std::function<void(const std::string& path)> load;
};

std::string shipped(const char* name, rig::io::DataKind kind) { return read_text(rig::io::find_data(name, kind)); }

// the solvers read their problem from the job's stdin
std::function<void(const std::string&)> through_solver(bool c2d) {
  return [c2d](const std::string& path) {
    std::istringstream in(read_text(path));
    std::ostringstream out, err;
    const rig::io::Streams s{in, out, err, {"lqi-gains", {}}};
    if (c2d) {
      rig::control::C2dOptions o;
      o.input = path;
      rig::control::lqi_gains_c2d(o, s);
    } else {
      rig::control::RiccatiOptions o;
      o.input = path;
      rig::control::lqi_gains_care(o, s);
    }
  };
}

std::vector<Kind> kinds() {
  using rig::io::DataKind;
  return {
      {"airsat model (rig.airsat-model/1)", shipped("airsat", DataKind::model), "body",
       [](const std::string& p) { (void)rig::sim::load_airsat_model(p); }},
      {"airsat as a plant for lqi-gains", shipped("airsat", DataKind::model), "body",
       [](const std::string& p) { (void)rig::control::load_plant(p); }},
      {"joint plant (rig.joint-model/1)", shipped("joint", DataKind::model), "name",
       [](const std::string& p) { (void)rig::control::load_plant(p); }},
      {"wheel-leg kinematics model", shipped("wheel-leg", DataKind::model), "name",
       [](const std::string& p) { (void)rig::kin::load_model(p); }},
      {"joint rig (rig.joint-rig/1)", shipped("joint-rig", DataKind::model), "name",
       [](const std::string& p) { (void)rig::sim::load_joint_model(p); }},
      {"design (rig.design/1)", shipped("airsat-lqi", DataKind::design), "plant",
       [](const std::string& p) {
         std::istringstream in;
         std::ostringstream out, err;
         rig::control::DesignOptions o;
         o.document = p;
         rig::control::lqi_gains_design(o, rig::io::Streams{in, out, err, {"lqi-gains", {}}});
       }},
      {"scenario (rig.scenario/1)", shipped("chapter7", DataKind::scenario), "events",
       [](const std::string& p) { (void)rig::sim::load_scenario(p); }},
      {"gains (rig.gains/1)", written_gains(), "K",
       [](const std::string& p) { (void)rig::sim::load_gains(p, 0.01); }},
      {"riccati problem, bare", "{\n  \"A\": [[0, 1], [0, 0]],\n  \"B\": [[0], [1]],\n  \"Q\": [[1, 0], [0, 1]],\n  \"R\": [[1]]\n}\n",
       "Q", through_solver(false)},
      {"lti model (rig.lti/1)", "{\n  \"schema\": \"rig.lti/1\",\n  \"A\": [[0, 1], [0, 0]],\n  \"B\": [[0], [1]],\n  \"dt\": 0.1\n}\n",
       "A", through_solver(true)},
  };
}

struct TempDir {
  fs::path path;
  TempDir() {
    char tmpl[] = "/tmp/rig-documents-XXXXXX";
    path = ::mkdtemp(tmpl);
  }
  ~TempDir() { fs::remove_all(path); }
};

// the diagnostic of a load that must fail with bad data
std::string refusal(const Kind& k, const fs::path& file) {
  try {
    k.load(file.string());
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::data);
    return e.diagnostic("test");
  }
  FAIL("the document was accepted: ", k.what);
  return {};
}

// the 1-based line of the first top-level `"key":` in text
int line_of_key(const std::string& text, const std::string& key) {
  const auto at = text.find("\n  \"" + key + "\"");
  REQUIRE(at != std::string::npos);
  return 2 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

} // namespace

TEST_CASE("every document type: a duplicate key and an unknown key are refused at the key's line:col") {
  TempDir dir;
  for (const Kind& k : kinds()) {
    CAPTURE(k.what);
    const fs::path file = dir.path / "doc.json";
    {
      // the document as given is read
      std::ofstream(file) << k.text;
      CHECK_NOTHROW(k.load(file.string()));
    }
    const std::size_t open = k.text.find('{');
    REQUIRE(open != std::string::npos);
    {
      // a copy of a top-level key at the start: refused where the original now stands, a line lower
      const std::string repeated = std::string("\n  \"") + k.repeated + "\": null,";
      const std::string text = k.text.substr(0, open + 1) + repeated + k.text.substr(open + 1);
      std::ofstream(file) << text;
      const std::string msg = refusal(k, file);
      const int line = line_of_key(k.text, k.repeated) + 1;
      CHECK_MESSAGE(std::regex_search(msg, std::regex(":" + std::to_string(line) + ":[0-9]+: .*duplicate key \"" + k.repeated +
                                                      "\": it was given at 2:3 already")),
                    msg);
    }
    {
      // a key the reader does not know, on line 2 at column 3
      const std::string text = k.text.substr(0, open + 1) + "\n  \"bogus_key\": 1," + k.text.substr(open + 1);
      std::ofstream(file) << text;
      const std::string msg = refusal(k, file);
      CHECK_MESSAGE(msg.find("doc.json:2:3: ") != std::string::npos, msg);
      CHECK_MESSAGE(msg.find("unknown key \"bogus_key\"") != std::string::npos, msg);
    }
  }
}

TEST_CASE("the Airsat model's nested sections are checked alike by the simulator and by lqi-gains --plant") {
  TempDir dir;
  std::string text = shipped("airsat", rig::io::DataKind::model);
  const std::string motor = "\"motor\": {";
  const auto at = text.find(motor);
  REQUIRE(at != std::string::npos);
  text.insert(at + motor.size(), "\n    \"zzunknown\": 1,");
  const fs::path file = dir.path / "doc.json";
  std::ofstream(file) << text;
  for (const Kind& k : kinds()) {
    if (k.what.rfind("airsat", 0) != 0) continue;
    CAPTURE(k.what);
    const std::string msg = refusal(k, file);
    CHECK_MESSAGE(msg.find("/motor: unknown key \"zzunknown\"") != std::string::npos, msg);
  }
}
