// SPDX-License-Identifier: MIT
// What the shortest-path engines (the visibility graph and the navigation mesh) share: the
// result of a query and the two models of where a path may pass.
#pragma once

#include <cspace/export.hpp>
#include <cspace/polygon.hpp>
#include <cspace/status.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cspace {

/// Where a path may pass at a pinch: a point where two obstacles (or an obstacle and the
/// bounds or an enclosure) meet at a single point, leaving the free region there as two or more
/// wedges (sectors) that touch only at that point. Diagonally adjacent blocked grid cells make one.
enum class Pinches {
  /// "open": the closed free region's own connectivity. A path may pass through a pinch from
  /// one sector into another (it touches both obstacles there).
  open,
  /// "closed": the any-angle benchmarks' model (no squeezing between obstacles that touch). A
  /// path that passes through a pinch, or bends there, stays in one sector; a start or goal at
  /// the pinch itself may leave into any of its sectors.
  closed,
};

/// "open" or "closed".
CSPACE_EXPORT const char* to_string(Pinches pinches);
/// The model of a name written by to_string(), or nothing.
CSPACE_EXPORT std::optional<Pinches> pinches_from_string(std::string_view name);

/// A shortest path and what it cost to find.
struct ShortestPath {
  /// found; no_path; start_blocked / goal_blocked (in an obstacle's interior, or its
  /// C-obstacle's); start_outside / goal_outside (beyond the bounds or enclosures).
  PathStatus status = PathStatus::no_path;
  std::string reason;                       ///< why not found, e.g. "start (3.5, 4) is inside obstacle 'A'"
  std::optional<std::size_t> obstacle;      ///< for a blocked start or goal: the obstacle's index in the scene
  double length = 0.0;                      ///< Euclidean length (0 when not found)
  std::vector<Point2> points;               ///< start, the graph vertices passed, goal
  /// Search nodes expanded: graph vertices settled (visibility graph), or intervals and
  /// corners expanded (navigation mesh; 0 when its line-of-sight walk found the path).
  std::size_t settled = 0;
  /// Edges added from start and goal (visibility graph), or search nodes generated (navigation
  /// mesh; the triangles crossed when its line-of-sight walk found the path).
  std::size_t query_edges = 0;
  double connect_seconds = 0.0;             ///< placing start and goal (and joining them to the graph)
  double search_seconds = 0.0;              ///< the graph search itself
};

}  // namespace cspace
