// SPDX-License-Identifier: MIT
// Outcomes shared by the planners.
#pragma once

namespace cspace {

/// Outcome of a path query.
enum class PathStatus {
  found,    ///< a path exists and was returned
  no_path,  ///< start and goal are not connected
};

}  // namespace cspace
