// SPDX-License-Identifier: MIT
// Private: the exact geometry of visibility (points, boundary edges, wedges), the naive
// visibility test and Lee's rotational sweep. Predicates run on interval arithmetic and fall
// back to CGAL's exact kernel when the interval cannot decide, so every decision is exact.
#pragma once

#include "detail/cgal.hpp"

#include <CGAL/Interval_nt.h>

#include <vector>

namespace cspace::detail::vis {

using Interval = CGAL::Interval_nt<false>;  // needs FPU rounding towards +inf: see Rounding

/// Sets the FPU rounding mode the interval predicates need, for the guard's lifetime.
using Rounding = CGAL::Protect_FPU_rounding<true>;

/// A point of the free region's boundary, or a query point.
struct Node {
  CPoint exact;
  Interval x, y;
  /// One (prev, next) pair of node ids per time the boundary passes through this point, with
  /// the free region on the left of prev -> this -> next. Empty for points in the interior;
  /// a query point inside an edge (a, b) has the one wedge (a, b).
  std::vector<std::pair<int, int>> wedges;
  /// Boundary edges with this point as an endpoint.
  std::vector<int> edges;
};

/// A directed boundary edge of the free region, the region on its left.
struct Edge {
  int a, b;
};

/// Node ids 0..base.size()-1 are boundary vertices; ids from base.size() on are query points.
class Geometry {
 public:
  Geometry(const std::vector<Node>& base, const std::vector<Edge>& edges, const std::vector<Node>& extra)
      : base_(base), edges_(edges), extra_(extra) {}

  int size() const { return static_cast<int>(base_.size() + extra_.size()); }
  int base_size() const { return static_cast<int>(base_.size()); }
  const Node& node(int i) const {
    return i < base_size() ? base_[static_cast<std::size_t>(i)] : extra_[static_cast<std::size_t>(i - base_size())];
  }
  const std::vector<Edge>& edges() const { return edges_; }

  /// Sign of the turn i -> j -> k: +1 left, -1 right, 0 collinear (exact).
  int orientation(int i, int j, int k) const;
  /// Sign of the lexicographic (x, then y) comparison of two points (exact).
  int compare_xy(int i, int j) const;
  /// True when v lies strictly between p and q on the segment pq.
  bool strictly_between(int p, int v, int q) const;
  /// True when the direction from v towards `toward` points strictly into the outside of the
  /// free region at v (into some exterior wedge, or across the edge v lies in).
  bool enters_exterior(int v, int toward) const;
  /// True when some wedge at v is a convex corner of an obstacle (exterior angle < 180°).
  bool is_convex_corner(int v) const;
  /// True when the line through u and v is tangent at v to some convex obstacle corner of v:
  /// that wedge's two boundary neighbours lie on one closed side of the line.
  bool tangent_at(int v, int u) const;

 private:
  const std::vector<Node>& base_;
  const std::vector<Edge>& edges_;
  const std::vector<Node>& extra_;
};

/// Does segment p-q stay in the closed free region? O(n): the test oracle.
bool visible_naive(const Geometry& g, int p, int q);

/// Lee's rotational sweep around p: sets visible[w] for every node w != p, in
/// O(n log n). `excluded[e]` marks the boundary edges that pass through p (they are accounted
/// for by p's wedges). `visible` must have g.size() entries.
void sweep_visibility(const Geometry& g, int p, const std::vector<char>& excluded, std::vector<char>& visible);

/// The edges to exclude for a source at node p: edges with an endpoint at p's position or
/// containing p.
std::vector<char> edges_through(const Geometry& g, int p);

}  // namespace cspace::detail::vis
