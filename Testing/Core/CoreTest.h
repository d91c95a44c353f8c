// A minimal assertion harness for the VTK-free core's tests: each failed check prints where and
// why, and the test exits non-zero if any failed.
#pragma once

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace coretest
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}
inline int Finish()
{
  if (Failures())
  {
    std::cerr << Failures() << " check(s) failed\n";
    return EXIT_FAILURE;
  }
  std::cout << "all checks passed\n";
  return EXIT_SUCCESS;
}
} // namespace coretest

#define CHECK(condition)                                                                           \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " #condition "\n";              \
      ++coretest::Failures();                                                                      \
    }                                                                                              \
  } while (0)

#define CHECK_NEAR(actual, expected, tolerance)                                                    \
  do                                                                                               \
  {                                                                                                \
    const double a_ = (actual), e_ = (expected);                                                   \
    if (!(std::abs(a_ - e_) <= (tolerance)))                                                       \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": " #actual " = " << a_ << ", expected " << e_  \
                << " within " << (tolerance) << "\n";                                              \
      ++coretest::Failures();                                                                      \
    }                                                                                              \
  } while (0)
