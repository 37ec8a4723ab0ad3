// SPDX-License-Identifier: MIT
// Private: scene checks shared by validate(Scene) and the readers.
#pragma once

#include <cspace/scene.hpp>

#include <optional>
#include <string>

namespace cspace::detail {

/// "start (1, 2) is inside obstacle 'A'" and the like, or nothing when `p` is free.
std::optional<std::string> placement_error(const Scene& scene, const Placement& p, const char* what);

/// The scene with a workspace: its own bounds or enclosures, or else the box around its
/// obstacles, start and goal grown by one unit (large enough for shortest paths and Bug).
Scene with_workspace(const Scene& scene);

}  // namespace cspace::detail
