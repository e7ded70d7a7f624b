#pragma once
// What `f` ends with: the exit status and message of the rig::Error it raises, or ok and "".
#include <functional>
#include <string>
#include <utility>

#include "rig/io/error.hpp"

namespace rig::test {

inline std::pair<rig::Exit, std::string> outcome(const std::function<void()>& f) {
  try {
    f();
  } catch (const rig::Error& e) {
    return {e.code(), e.message()};
  }
  return {rig::Exit::ok, ""};
}

} // namespace rig::test
