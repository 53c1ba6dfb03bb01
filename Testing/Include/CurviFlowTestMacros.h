// SPDX-License-Identifier: BSD-3-Clause
// Check macros shared by all CurviFlow C++ tests: print the failed condition and fail.
#ifndef CurviFlowTestMacros_h
#define CurviFlowTestMacros_h

#include <cstdlib>
#include <iostream>

#define CF_CHECK(cond)                                                                             \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " #cond << std::endl;           \
      return EXIT_FAILURE;                                                                         \
    }                                                                                              \
  } while (0)

#define CF_CHECK_MSG(cond, msg)                                                                    \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " #cond << ": " << msg          \
                << std::endl;                                                                      \
      return EXIT_FAILURE;                                                                         \
    }                                                                                              \
  } while (0)

#endif
