#pragma once
// The message of a usage error (exit 2) that `f` must raise; a test failure when it raises none.
#include <doctest/doctest.h>

#include <functional>
#include <string>

#include "rig/io/error.hpp"

namespace rig::test {

inline std::string usage_message(const std::function<void()>& f) {
  try {
    f();
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::usage);
    return e.message();
  }
  FAIL("no error");
  return {};
}

} // namespace rig::test
