// Which inputs and outputs of sim-run may be standard streams.
#include <doctest/doctest.h>

#include <functional>

#include "rig/sim/run_streams.hpp"
#include "rig/io/error.hpp"

namespace {

rig::Exit code_of(const std::function<void()>& f, std::string* message = nullptr) {
  try {
    f();
  } catch (const rig::Error& e) {
    if (message != nullptr) *message = e.message();
    return e.code();
  }
  return rig::Exit::ok;
}

} // namespace

TEST_CASE("--summary - is refused: standard output carries the log") {
  std::string msg;
  CHECK(code_of([] { rig::sim::check_run_streams("ref.csv", "g.json", "-"); }, &msg) == rig::Exit::usage);
  CHECK(msg.find("--summary -") == 0);
  CHECK(code_of([] { rig::sim::check_run_streams("-", "g.json", "-"); }) == rig::Exit::usage);
  CHECK(code_of([] { rig::sim::check_run_streams("-", "g.json", "run.json"); }) == rig::Exit::ok);
  CHECK(code_of([] { rig::sim::check_run_streams("-", "g.json", ""); }) == rig::Exit::ok);
}

TEST_CASE("--gains - reads standard input only when the reference is a file") {
  std::string msg;
  CHECK(code_of([] { rig::sim::check_run_streams("ref.csv", "-", ""); }) == rig::Exit::ok);
  CHECK(code_of([] { rig::sim::check_run_streams("-", "-", ""); }, &msg) == rig::Exit::usage);
  CHECK(msg.find("standard input") != std::string::npos);
  CHECK(code_of([] { rig::sim::check_run_streams("", "-", ""); }) == rig::Exit::usage);
}
