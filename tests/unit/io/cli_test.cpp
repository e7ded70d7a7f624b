#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "rig/io/cli.hpp"
#include "rig/version.hpp"

namespace io = rig::io;
namespace fs = std::filesystem;

TEST_CASE("provenance quotes what a shell would need quoted") {
  const char* args[] = {"prog", "sine", "--a1", "0.1", "two words", "it's"};
  CHECK(io::provenance("prog", 6, const_cast<char**>(args)) ==
        "# prog " + std::string(rig::version) + " sine --a1 0.1 'two words' 'it'\\''s'");
}

TEST_CASE("output: a file appears only when committed") {
  const fs::path dir = fs::temp_directory_path() / "rig-cli-test-output";
  fs::create_directories(dir);
  const fs::path target = dir / "out.txt";
  fs::remove(target);
  {
    io::Output out(target.string());
    out.stream() << "partial";
  }
  CHECK_FALSE(fs::exists(target));
  CHECK(fs::is_empty(dir));
  {
    io::Output out(target.string());
    out.stream() << "whole";
    out.commit();
  }
  std::ifstream in(target);
  std::string s;
  in >> s;
  CHECK(s == "whole");
  fs::remove_all(dir);
}

TEST_CASE("output: an unwritable folder is an I/O error") {
  try {
    io::Output out("/nonexistent-folder/x.csv");
    FAIL("no error");
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::io);
  }
}

TEST_CASE("run_program maps errors to exit codes") {
  CHECK(io::run_program("p", [] { return 0; }) == 0);
  CHECK(io::run_program("p", []() -> int { rig::fail_data("x"); }) == 65);
  CHECK(io::run_program("p", []() -> int { rig::fail_usage("x"); }) == 2);
  CHECK(io::run_program("p", []() -> int { throw rig::Error(rig::Exit::no_input, "x"); }) == 66);
  CHECK(io::run_program("p", []() -> int {
          CLI::App app;
          const char* argv[] = {"p", "--nope"};
          io::parse(app, 2, const_cast<char**>(argv));
          return 0;
        }) == 2);
}

TEST_CASE("find_model looks in share/rig") {
  try {
    io::find_model("no-such-model");
    FAIL("no error");
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::no_input);
  }
}
