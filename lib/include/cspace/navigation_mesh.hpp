// SPDX-License-Identifier: MIT
// Any-angle shortest paths on a navigation mesh: the free region triangulated, searched with
// Polyanya's interval search.
#pragma once

#include <cspace/export.hpp>
#include <cspace/polygon.hpp>
#include <cspace/region.hpp>
#include <cspace/scene.hpp>
#include <cspace/shortest_path.hpp>

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

namespace cspace {

/// What to build the mesh for.
struct NavigationMeshOptions {
  /// C-space mode: plan for this robot's reference point among its C-obstacles at heading
  /// `theta_degrees`; nothing (or a robot without vertices) plans for a point.
  std::optional<Polygon> robot;
  double theta_degrees = 0.0;        ///< robot heading, degrees
  Pinches pinches = Pinches::open;   ///< where two obstacles meet at a point: open or closed
  /// Before searching, walk the triangles the straight segment from start to goal crosses; when
  /// it stays in the free region it is the path, and no search runs. Costs the triangles
  /// crossed (exact orientations only); off, every query runs the interval search (for
  /// measuring the search alone).
  bool line_of_sight = true;
};

/// The free region of a scene as a navigation mesh, for any-angle shortest paths without a
/// visibility graph. The free region is the one VisibilityGraph uses (obstacles merged by exact
/// union, bounded by the bounds or enclosures or else the grown bounding box; for a robot, its
/// free space at one heading); its constrained Delaunay triangulation (CGAL, exact: no point is
/// added, the boundary edges are the constraints) is kept as triangles with their neighbours.
/// A query runs Polyanya's interval search (Cui, Harabor, Grastien, "Compromise-free
/// Pathfinding on a Navigation Mesh", IJCAI 2017): search nodes are a root (the start or a
/// corner the path bends at) and the cone of directions through a triangle edge it sees,
/// ordered by f = g + h, h the shortest distance from the root through the edge's interval to
/// the goal. Every decision (sides of lines, cone emptiness, which sector of a pinch a direction
/// is in) is an exact predicate on the exact coordinates; lengths are rounded only in the
/// search's ordering, and the reported length is the double nearest the exact length of the
/// path found, as VisibilityGraph's is. The result is the same shortest length as the
/// visibility graph's for the same pinch model (tested against it on random and shipped
/// scenes). Preparation is the union's O((n + k) log n) (k crossings of obstacle edges) plus the
/// triangulation's O(n log n) expected; a query costs the
/// triangles its search reaches, never a sweep over the whole map. Thread safety: a built mesh
/// is immutable; shortest_path() may run on any number of threads at once.
class CSPACE_EXPORT NavigationMesh {
 public:
  /// Builds the mesh. InvalidArgument for an invalid scene or robot.
  explicit NavigationMesh(const Scene& scene, const NavigationMeshOptions& options = {});
  ~NavigationMesh();
  NavigationMesh(NavigationMesh&&) noexcept;
  NavigationMesh& operator=(NavigationMesh&&) noexcept;

  /// Mesh vertices: the free region's boundary vertices where the boundary turns (vertices
  /// where it runs straight on, as where two merged obstacles met along a line, are left out).
  std::size_t vertex_count() const;
  /// Triangles of the free region.
  std::size_t triangle_count() const;
  /// The triangles, vertices rounded to doubles, counter-clockwise (for drawing).
  std::vector<std::array<Point2, 3>> triangles() const;
  /// The free region the mesh covers (for C-space mode, the robot's free space).
  const Region& free_region() const;
  /// Seconds spent building: the union and free region, their boundary, the triangulation and
  /// the search structures; everything before the first query.
  double build_seconds() const;
  /// Seconds of that spent triangulating and building the search structures.
  double mesh_seconds() const;
  /// The pinch model the mesh was built for.
  Pinches pinches() const;

  /// The shortest path from `start` to `goal` in the closed free region, under the mesh's pinch
  /// model. Statuses as VisibilityGraph::shortest_path(): start_blocked / goal_blocked (naming
  /// the obstacle), start_outside / goal_outside, no_path; points on the boundary are accepted.
  /// `settled` counts the search nodes expanded (the start's own expansion included),
  /// `query_edges` those generated; a path found by the line-of-sight walk
  /// (NavigationMeshOptions::line_of_sight) has settled 0 and query_edges the triangles crossed;
  /// both are 0 when no search ran (the start is the goal, a point is refused, or start and goal
  /// lie in different connected parts).
  ShortestPath shortest_path(const ExactPoint2& start, const ExactPoint2& goal) const;

  struct Impl;  ///< private

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace cspace
