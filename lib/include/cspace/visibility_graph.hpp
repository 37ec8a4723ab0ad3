// SPDX-License-Identifier: MIT
// Visibility graphs among polygonal obstacles, and shortest paths on them.
#pragma once

#include <cspace/export.hpp>
#include <cspace/polygon.hpp>
#include <cspace/region.hpp>
#include <cspace/scene.hpp>
#include <cspace/shortest_path.hpp>
#include <cspace/status.hpp>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cspace {

/// How VisibilityGraph finds its edges.
enum class VisibilityMethod {
  naive,    ///< every pair of vertices against every edge, O(n³): the test oracle
  sweep,    ///< Lee's rotational sweep from every vertex, O(n² log n) (Lee 1978)
  reduced,  ///< the sweep from convex obstacle corners only, keeping bitangent edges
};

/// What to build the graph for.
struct VisibilityOptions {
  VisibilityMethod method = VisibilityMethod::sweep;  ///< construction
  /// C-space mode: plan for this robot's reference point among its C-obstacles at heading
  /// `theta_degrees` (free_space()); nothing (or a robot without vertices) plans for a point.
  std::optional<Polygon> robot;
  double theta_degrees = 0.0;  ///< robot heading, degrees
  /// Threads that sweep sources while building: 0 = one per core, 1 = none (the caller's
  /// thread does all the work). Graphs of fewer than 256 vertices always use one.
  unsigned threads = 0;
  /// Where two obstacles meet at a point: open (paths pass through it) or closed.
  Pinches pinches = Pinches::open;
};

/// Shortest-path search on the graph (Boost.Graph).
enum class SearchAlgorithm {
  dijkstra,  ///< boost::dijkstra_shortest_paths, stopped when the goal is settled
  astar,     ///< boost::astar_search with the Euclidean distance to the goal
};

/// The visibility graph of a scene's free region: its vertices are the vertices of the
/// region's boundary, its edges the pairs that see each other. Obstacles are closed sets
/// merged by exact union; a segment is an edge when it stays in the closed free region (it may
/// run along boundaries, touch vertices and pass through a point where two obstacles meet at a
/// single vertex, never the interior of an obstacle, and never leaves the bounds or
/// enclosures). All decisions are exact. A scene without bounds or enclosures is bounded by
/// its obstacles', start's and goal's bounding box grown by 1 unit on every side (shortest
/// paths never need more). Queries join start and goal at query time, so one graph serves many
/// queries. Thread safety: a built graph is immutable; shortest_path() may run on any number of
/// threads at once on one graph (each query keeps its start's and goal's arcs to itself).
class CSPACE_EXPORT VisibilityGraph {
 public:
  /// Builds the graph. InvalidArgument for an invalid scene or robot. An exception in a worker
  /// thread stops the others and is rethrown here.
  explicit VisibilityGraph(const Scene& scene, const VisibilityOptions& options = {});
  ~VisibilityGraph();
  VisibilityGraph(VisibilityGraph&&) noexcept;
  VisibilityGraph& operator=(VisibilityGraph&&) noexcept;

  /// Number of graph vertices (boundary vertices of the free region; for the reduced graph,
  /// only those at convex obstacle corners).
  std::size_t vertex_count() const;
  /// Number of undirected edges.
  std::size_t edge_count() const;
  /// Vertex positions (rounded to doubles).
  const std::vector<Point2>& vertices() const;
  /// Edges as vertex index pairs (i < j), sorted.
  const std::vector<std::pair<std::size_t, std::size_t>>& edges() const;
  /// The free region the graph lives in (for C-space mode, the robot's free space).
  const Region& free_region() const;
  /// Seconds spent building (union, free region and visibility).
  double build_seconds() const;
  /// Seconds of that spent finding the edges.
  double visibility_seconds() const;

  /// The shortest path from `start` to `goal` in the closed free region. Each point is joined
  /// to the vertices it sees by one rotational sweep, O(n log n). A point outside the free
  /// region gives status start_blocked / goal_blocked (in an obstacle's interior or a
  /// C-obstacle, naming it) or start_outside / goal_outside (beyond the bounds or enclosures);
  /// points on the boundary are accepted.
  ShortestPath shortest_path(const ExactPoint2& start, const ExactPoint2& goal,
                             SearchAlgorithm search = SearchAlgorithm::astar) const;

  struct Impl;  ///< private

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace cspace
