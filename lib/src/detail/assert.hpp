// SPDX-License-Identifier: MIT
// Private: checks of internal invariants. CSPACE_ASSERT is always on (for cheap checks whose
// failure would otherwise be reported as an outcome, such as "no path"); CSPACE_DEBUG_ASSERT
// only in builds without NDEBUG (for checks that cost more than the work they guard). Both throw
// cspace::InternalError, so a test that trips one fails instead of passing on a wrong outcome.
#pragma once

#include <cspace/error.hpp>

namespace cspace::detail {

[[noreturn]] void internal_error(const char* condition, const char* file, int line, const char* message);

}  // namespace cspace::detail

#define CSPACE_ASSERT(condition, message)                                                  \
  do {                                                                                     \
    if (!(condition)) ::cspace::detail::internal_error(#condition, __FILE__, __LINE__, message); \
  } while (false)

#ifdef NDEBUG
#define CSPACE_DEBUG_ASSERT(condition, message) \
  do {                                          \
  } while (false)
#else
#define CSPACE_DEBUG_ASSERT(condition, message) CSPACE_ASSERT(condition, message)
#endif
