// find_data (data.hpp): one search of share/rig for models, designs and scenarios (in the suite, CI).
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "rig/io/data.hpp"
#include "rig/io/error.hpp"

namespace io = rig::io;
namespace fs = std::filesystem;

TEST_CASE("find_data: a name in its kind's folder of $RIG_SHARE, with or without .json; a path as given") {
  // the suite runs with RIG_SHARE set to the source tree's share/rig
  REQUIRE(std::getenv("RIG_SHARE") != nullptr);
  const fs::path share = std::getenv("RIG_SHARE");
  CHECK(io::find_data("airsat", io::DataKind::model) == share / "airsat.json");
  CHECK(io::find_data("airsat.json", io::DataKind::model) == share / "airsat.json");
  CHECK(io::find_data("airsat-lqi", io::DataKind::design) == share / "airsat-lqi.json");
  CHECK(io::find_data("chapter7", io::DataKind::scenario) == share / "scenarios" / "chapter7.json");
  // a scenario is not looked for among the models, nor a model among the scenarios
  CHECK_THROWS_AS((void)io::find_data("airsat", io::DataKind::scenario), rig::Error);
  CHECK_THROWS_AS((void)io::find_data("chapter7", io::DataKind::model), rig::Error);
  const std::string path = (share / "scenarios" / "chapter7.json").string();
  CHECK(io::find_data(path, io::DataKind::scenario) == path);
  // a path with a folder is never searched for
  CHECK_THROWS_AS((void)io::find_data("nowhere/airsat", io::DataKind::model), rig::Error);
}

TEST_CASE("find_data: a missing model, design or scenario exits 66 naming it") {
  try {
    io::find_data("no-such-model", io::DataKind::model);
    FAIL("no error");
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::no_input);
    CHECK(e.message().rfind("cannot find model 'no-such-model': not a file, nor a model in share/rig", 0) == 0);
  }
  try {
    io::find_data("no-such-scenario", io::DataKind::scenario);
    FAIL("no error");
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::no_input);
    CHECK(e.message() == "cannot find scenario 'no-such-scenario': not a file, nor a scenario in share/rig/scenarios");
  }
}
