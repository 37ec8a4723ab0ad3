// SPDX-License-Identifier: MIT
// Private (Bug module): the Bug 1 / Bug 2 walker on a BugWorld, separate from run_bug()'s scene
// handling so it can be tested on hand-made worlds.
#pragma once

#include <cspace/bug.hpp>

#include "bug/world.hpp"

namespace cspace::detail {

/// Runs Bug 1 or Bug 2 from `start` to `goal`, both in the world's closed free region (the
/// caller checks). Status found or no_path (the algorithm's own failure rule); a broken
/// invariant (no boundary at a hit point, a walk that does not close) throws InternalError.
BugResult walk_bug(const BugWorld& world, const CPoint& start, const CPoint& goal, const BugOptions& options);

}  // namespace cspace::detail
