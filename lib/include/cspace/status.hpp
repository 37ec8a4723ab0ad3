// SPDX-License-Identifier: MIT
// The outcomes of path queries: one vocabulary for every planner, every app's JSON and the
// bindings.
#pragma once

#include <cspace/export.hpp>

#include <optional>
#include <string_view>

namespace cspace {

/// The outcome of a path query (visibility graph, grid search, Bug). Expected outcomes are
/// statuses, never exceptions; bad arguments (a malformed scene, a negative weight) throw
/// InvalidArgument, and a broken internal invariant throws InternalError. Each has a fixed
/// lower-case name (to_string()), which is what every app's `--json` prints under "status".
enum class PathStatus {
  found,          ///< "found": a path from start to goal was returned
  /// "no_path": start and goal are not connected. For Bug, the algorithm's own proof, which
  /// holds for the free region without its pinch points: a boundary-following robot keeps to
  /// the free wedge it is in, so it does not cross a point where obstacles meet at a vertex
  /// (the visibility graph does).
  no_path,
  start_blocked,  ///< "start_blocked": the start is inside an obstacle (or its C-obstacle, or a blocked cell)
  goal_blocked,   ///< "goal_blocked": the goal is
  start_outside,  ///< "start_outside": the start is outside the bounds, enclosures or grid
  goal_outside,   ///< "goal_outside": the goal is
  limit_reached,  ///< "limit_reached": a time, expansion or step limit ended the search first
};

/// The status's name: "found", "no_path", "start_blocked", "goal_blocked", "start_outside",
/// "goal_outside" or "limit_reached".
CSPACE_EXPORT const char* to_string(PathStatus status);

/// The status of a name written by to_string(), or nothing.
CSPACE_EXPORT std::optional<PathStatus> path_status_from_string(std::string_view name);

}  // namespace cspace
