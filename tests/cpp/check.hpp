// The failure counter and CHECK macro of the C++ consumer tests (tests/cpp/test_*.cpp):
// a failed check prints its message and the test's main() returns non-zero.
#pragma once

#include <cstdio>

namespace p3p_test {
inline int failures = 0;
}  // namespace p3p_test

#define CHECK(cond, ...)                 \
  do {                                   \
    if (!(cond)) {                       \
      std::printf("FAIL: " __VA_ARGS__); \
      std::printf("\n");                 \
      ++p3p_test::failures;              \
    }                                    \
  } while (0)
