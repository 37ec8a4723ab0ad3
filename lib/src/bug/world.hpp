// SPDX-License-Identifier: MIT
// Private (Bug module): what a tactile robot can sense of the free region, on the shared
// Boundary: its rings as exact point loops, the connected piece of the outside each ring bounds
// (the obstacles of the length bounds), where a segment meets the boundary, and the wedges and
// free directions at any point.
#pragma once

#include "boundary/boundary.hpp"
#include "detail/rational.hpp"

#include <map>
#include <utility>
#include <vector>

namespace cspace::detail {

/// A boundary loop as exact points, the free region on its left going forward.
struct BugRing {
  std::vector<CPoint> v;
  std::vector<mpq_class> squares;  ///< exact squared length of edge i (v[i] to v[i + 1])
  double perimeter = 0;            ///< the nearest double of the exact perimeter
  std::size_t obstacle = 0;  ///< the connected piece of the outside it bounds
  std::size_t size() const { return v.size(); }
  const CPoint& at(std::size_t i) const { return v[i % v.size()]; }
};

/// Where the boundary passes through a point: the neighbours before and after it on a ring (for
/// a point inside an edge, that edge's ends).
struct BugWedge {
  std::size_t ring;
  std::size_t index;  ///< vertex index, or the edge's first vertex
  bool on_edge;
  CPoint prev, next;
};

class BugWorld {
 public:
  /// The world of `free` (its Boundary must be `boundary`). Obstacles are the connected pieces of
  /// the outside of the free region (an obstacle touching the bounds is one piece with
  /// everything beyond them); each ring bounds exactly one.
  BugWorld(const Boundary& boundary, const Region& free);
  /// A world whose obstacles are given: `ring_obstacle[r]` is the piece ring r bounds (for
  /// tests of the walker on hand-made worlds).
  BugWorld(const Boundary& boundary, const std::vector<std::size_t>& ring_obstacle);

  const Boundary& boundary() const { return boundary_; }
  const std::vector<BugRing>& rings() const { return rings_; }
  double obstacle_perimeter(std::size_t k) const { return obstacle_perimeters_[k]; }
  /// Adds weight·(obstacle k's exact perimeter) to a sum of square roots, edge by edge.
  void add_perimeter_terms(std::size_t k, const mpq_class& weight, std::vector<RootTerm>& terms) const;
  std::size_t vertex_count() const { return vertex_count_; }
  /// Where the boundary passes through a point more than once (obstacles meeting at a vertex):
  /// its occurrences as (ring, vertex index); null at every other point.
  const std::vector<std::pair<std::size_t, std::size_t>>* occurrences(const CPoint& p) const;

  /// In the closed free region? (Boundary::locate.)
  bool contains(const CPoint& q) const { return boundary_.locate(q).free(); }
  /// The wedges of the boundary at q (none off the boundary).
  std::vector<BugWedge> wedges(const CPoint& q) const;
  /// Does the direction from q towards `toward` point strictly into the outside through w?
  static bool into_outside(const CPoint& q, const BugWedge& w, const CPoint& toward);
  /// ... through any wedge at q?
  bool blocked(const CPoint& q, const CPoint& toward) const;
  /// The points where segment a-b meets the boundary, with a and b, sorted from a.
  std::vector<CPoint> breakpoints(const CPoint& a, const CPoint& b) const;

 private:
  void build_rings();
  void sum_perimeters();
  const Boundary& boundary_;
  std::vector<BugRing> rings_;
  std::vector<double> obstacle_perimeters_;
  std::vector<std::vector<std::size_t>> obstacle_rings_;  // the rings of each obstacle
  std::map<int, std::vector<std::pair<std::size_t, std::size_t>>> shared_;  // by node id
  std::size_t vertex_count_ = 0;
};

}  // namespace cspace::detail
