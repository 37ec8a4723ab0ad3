// SPDX-License-Identifier: MIT
// Library version.
#pragma once

#include <cspace/export.hpp>

namespace cspace {

/// The library's version as "MAJOR.MINOR.PATCH" (of the shared library actually loaded).
CSPACE_EXPORT const char* version() noexcept;

}  // namespace cspace
