#pragma once
// An invariant of a fuzz target: when it does not hold, the expression and its line go to stderr
// and the process aborts, which libFuzzer reports as a crash (and keeps the input).
#include <cstdio>
#include <cstdlib>

#define FUZZ_CHECK(condition)                                                                   \
  do {                                                                                          \
    if (!(condition)) {                                                                         \
      std::fprintf(stderr, "%s:%d: invariant broken: %s\n", __FILE__, __LINE__, #condition);    \
      std::abort();                                                                             \
    }                                                                                           \
  } while (false)
