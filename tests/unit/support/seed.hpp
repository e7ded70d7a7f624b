#pragma once
// Seed and size of randomized tests: RIG_TEST_SEED and RIG_TEST_SCALE let CI run more cases.
#include <cstdint>
#include <cstdlib>
#include <string>

namespace rig::test {

//! The seed of randomized tests (RIG_TEST_SEED, default 20261213); printed on failure by callers.
inline std::uint64_t seed() {
  const char* s = std::getenv("RIG_TEST_SEED");
  return s != nullptr ? std::strtoull(s, nullptr, 10) : 20261213u;
}

//! A case count scaled by RIG_TEST_SCALE (default 1).
inline std::size_t cases(std::size_t base) {
  const char* s = std::getenv("RIG_TEST_SCALE");
  const double scale = s != nullptr ? std::strtod(s, nullptr) : 1.0;
  return static_cast<std::size_t>(static_cast<double>(base) * (scale > 0 ? scale : 1.0));
}

} // namespace rig::test
