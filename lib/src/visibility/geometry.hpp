// SPDX-License-Identifier: MIT
// Private (visibility module): the exact predicates of visibility over a Boundary's nodes and
// edges plus query points, the naive visibility test and Lee's rotational sweep. Predicates first evaluate in doubles with a
// rigorous error bound and fall back to exact rational arithmetic (GMP) when the bound cannot
// decide, so every decision is exact; the data is read-only, so sweeps may run in parallel.
#pragma once

#include "boundary/boundary.hpp"

#include <vector>

namespace cspace::detail::vis {

/// A boundary point or a query point (the boundary module's node).
using Node = BoundaryNode;
/// A directed boundary edge, the free region on its left.
using Edge = BoundaryEdge;

/// Node ids 0..base.size()-1 are boundary vertices; ids from base.size() on are query points.
class Geometry {
 public:
  /// `closed_pinches`: Pinches::closed, a segment through a pinch may not pass from one of its
  /// free sectors into another (the sweep and the naive test both honour it).
  Geometry(const std::vector<Node>& base, const std::vector<Edge>& edges, const std::vector<Node>& extra,
           bool closed_pinches = false);

  int size() const { return static_cast<int>(base_.size() + extra_.size()); }
  int base_size() const { return static_cast<int>(base_.size()); }
  const Node& node(int i) const {
    return i < base_count_ ? base_data_[i] : extra_data_[i - base_count_];
  }
  const std::vector<Edge>& edges() const { return edges_; }

  /// Sign of the turn i -> j -> k: +1 left, -1 right, 0 collinear (exact).
  int orientation(int i, int j, int k) const {
    if (i == j || j == k || i == k) return 0;  // shared endpoints are common: no arithmetic
    const XY& a = xy_[static_cast<std::size_t>(i)];
    const XY& b = xy_[static_cast<std::size_t>(j)];
    const XY& c = xy_[static_cast<std::size_t>(k)];
    const double d = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (d > orientation_bound_) return 1;
    if (d < -orientation_bound_) return -1;
    return exact_orientation_of(i, j, k, a, b, c);
  }
  /// The nearest doubles of a node's coordinates (a compact copy, for cache-friendly filters).
  struct XY {
    double x, y;
  };
  const XY& xy(int i) const { return xy_[static_cast<std::size_t>(i)]; }
  /// Side of point k against the line of boundary edge e: orientation(a, b, k) (exact). Reads
  /// one compact copy of the edge's coordinates, so sweeps that test many edges stay in cache.
  int side(int e, int k) const {
    const EdgeXY& s = edge_xy_[static_cast<std::size_t>(e)];
    const XY& c = xy_[static_cast<std::size_t>(k)];
    const double d = (s.bx - s.ax) * (c.y - s.ay) - (s.by - s.ay) * (c.x - s.ax);
    if (d > orientation_bound_) return 1;
    if (d < -orientation_bound_) return -1;
    const Edge& edge = edges_[static_cast<std::size_t>(e)];
    if (k == edge.a || k == edge.b) return 0;
    return exact_orientation_of(edge.a, edge.b, k, xy_[static_cast<std::size_t>(edge.a)],
                                xy_[static_cast<std::size_t>(edge.b)], c);
  }
  /// A boundary edge at a vertex, with its other endpoint.
  struct Incidence {
    int edge, other;
  };
  /// The boundary edges with v as an endpoint (a compact copy of `Node::edges`).
  const Incidence* incident_begin(int v) const { return incidence_.data() + incidence_start_[static_cast<std::size_t>(v)]; }
  const Incidence* incident_end(int v) const { return incidence_.data() + incidence_start_[static_cast<std::size_t>(v) + 1]; }
  /// A wedge at a node (prev, this, next) with its turn orientation(this, prev, next), in a
  /// compact copy of the nodes' wedges.
  struct Wedge {
    int prev, next, turn;
  };
  const Wedge* wedges_begin(int v) const { return wedge_.data() + wedge_start_[static_cast<std::size_t>(v)]; }
  const Wedge* wedges_end(int v) const { return wedge_.data() + wedge_start_[static_cast<std::size_t>(v) + 1]; }
  /// Sign of the lexicographic (x, then y) comparison of two points (exact).
  int compare_xy(int i, int j) const;
  /// True when v lies strictly between p and q on the segment pq.
  bool strictly_between(int p, int v, int q) const;
  /// True when the direction from v towards `toward` points strictly into the outside of the
  /// free region at v (into some exterior wedge, or across the edge v lies in).
  bool enters_exterior(int v, int toward) const;
  /// True when some wedge at v is a convex corner of an obstacle (exterior angle < 180°).
  bool is_convex_corner(int v) const;
  bool closed_pinches() const { return closed_pinches_; }
  /// For v strictly inside the segment a-b, with neither direction from v into the exterior:
  /// do the two directions lie in different free sectors of v (wedges on both sides of the
  /// line)? Always false at a node with fewer than two wedges. Exact.
  bool crosses_pinch(int v, int a, int b) const;
  /// The free sector at v holding the direction towards u, as the index of the wedge it
  /// follows counter-clockwise (the first wedge's `next` side met turning clockwise from the
  /// direction); 0 at a node with fewer than two wedges. Exact.
  int sector_of(int v, int u) const;
  /// True when the line through u and v is tangent at v to some convex obstacle corner of v:
  /// that wedge's two boundary neighbours lie on one closed side of the line.
  bool tangent_at(int v, int u) const;

 private:
  // The exact stage. Three points on one vertical or horizontal line (the common exact case on
  // grid-like maps) are settled by comparing their coordinates exactly, without arithmetic.
  // (Out of line, so the filters above stay small enough to inline.)
  int exact_orientation_of(int i, int j, int k, const XY& a, const XY& b, const XY& c) const;

  const std::vector<Node>& base_;
  const std::vector<Edge>& edges_;
  const std::vector<Node>& extra_;
  struct EdgeXY {
    double ax, ay, bx, by;
  };
  std::vector<XY> xy_;
  std::vector<EdgeXY> edge_xy_;
  std::vector<Incidence> incidence_;
  std::vector<std::size_t> incidence_start_;
  std::vector<Wedge> wedge_;
  std::vector<std::size_t> wedge_start_;
  std::vector<char> doubles_exact_;
  const Node* base_data_;
  const Node* extra_data_;
  int base_count_;
  bool closed_pinches_;
  double orientation_bound_;  // |double determinant - exact| is below this for any three nodes
  double coordinate_bound_;   // |double coordinate - exact| is below this for any node
};

/// Does segment p-q stay in the closed free region? O(n): the test oracle.
bool visible_naive(const Geometry& g, int p, int q);

/// Lee's rotational sweep around p: sets visible[w] for every node w != p, in
/// O(n log n). `excluded[e]` marks the boundary edges that pass through p (they are accounted
/// for by p's wedges). `visible` must have g.size() entries. Only the free directions at p are
/// swept; with `tangent_only` at a convex corner, only directions along which the line is
/// tangent to that corner (others are left not visible). Targets at one point (a query point
/// at a boundary vertex) get one answer.
void sweep_visibility(const Geometry& g, int p, const std::vector<char>& excluded, std::vector<char>& visible,
                      bool tangent_only = false);

/// The edges to exclude for a source at node p: edges with an endpoint at p's position or
/// containing p.
std::vector<char> edges_through(const Geometry& g, int p);

}  // namespace cspace::detail::vis
