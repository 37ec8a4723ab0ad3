// SPDX-License-Identifier: MIT
// Private (boundary module): the boundary of a closed polygonal free region, built once from a
// Region and shared by the visibility graph and Bug: exact nodes, directed edges with the free
// region on their left, rings, the wedges at each point, and exact point location.
#pragma once

#include <cspace/region.hpp>

#include "boundary/node.hpp"

#include <utility>
#include <vector>

namespace cspace::detail {

/// A point of the boundary (or a query point): its exact value and, per time the boundary
/// passes through it, a wedge (prev, next) of node ids with the free region on the left of
/// prev → this → next. A point where two obstacles meet at a vertex has two wedges; a query
/// point in the interior of the free region has none, and one inside an edge (a, b) has the
/// straight wedge (a, b).
struct BoundaryNode : ExactNode {
  std::vector<std::pair<int, int>> wedges;
  /// Per wedge, orientation(this, prev, next): +1 where the outside's wedge is convex (a convex
  /// obstacle corner), −1 reflex, 0 straight.
  std::vector<signed char> turns;
  /// Boundary edges with this point as an endpoint.
  std::vector<int> edges;
};

/// A directed boundary edge a → b, the free region on its left; edge `index` of ring `ring`.
struct BoundaryEdge {
  int a, b;
  int ring, index;
};

/// One closed loop of the boundary: its nodes in order (the free region on the left going
/// forward; outer boundaries counter-clockwise, holes clockwise), edge k running from nodes[k]
/// to nodes[k + 1], and the polygon of the Region it belongs to.
struct BoundaryRing {
  std::vector<int> nodes;
  std::vector<int> edges;
  int component;
  std::size_t size() const { return nodes.size(); }
};

/// Where a point lies relative to the closed free region.
struct Location {
  enum class Kind {
    exterior,  ///< outside the free region (in an obstacle, or beyond the bounds)
    interior,  ///< inside it, off the boundary
    vertex,    ///< at boundary node `index`
    edge,      ///< inside boundary edge `index`
  };
  Kind kind = Kind::exterior;
  int index = -1;
  bool free() const { return kind != Kind::exterior; }
};

/// The boundary of a Region. Every point the boundary passes through is one node, however
/// many times it passes; the Region's polygons come from an arrangement (or are disjoint), so no
/// node lies inside another edge. Immutable after construction: any number of threads may read
/// it at once.
class Boundary {
 public:
  explicit Boundary(const Region& free);

  const std::vector<BoundaryNode>& nodes() const { return nodes_; }
  const std::vector<BoundaryEdge>& edges() const { return edges_; }
  const std::vector<BoundaryRing>& rings() const { return rings_; }
  const BoundaryNode& node(int i) const { return nodes_[static_cast<std::size_t>(i)]; }
  const BoundaryEdge& edge(int e) const { return edges_[static_cast<std::size_t>(e)]; }
  /// The node at point p, or −1 (O(log n)).
  int find_node(const CPoint& p) const;

  /// Where p lies, exactly: at a node, inside an edge, or in the interior or exterior of the
  /// free region (the parity of boundary crossings of a ray from p). O(n).
  Location locate(const CPoint& p) const;
  /// The wedges of a located point: a node's, or the edge's straight wedge, or none.
  std::vector<std::pair<int, int>> wedges_at(const Location& where) const;

  /// Does the direction from p towards `toward` point strictly into the outside of the free
  /// region through one of these wedges at p (each running counter-clockwise from prev − p to
  /// next − p outside the region)? Exact.
  bool enters_exterior(const CPoint& p, const std::vector<std::pair<int, int>>& wedges, const CPoint& toward) const;

 private:
  std::vector<BoundaryNode> nodes_;
  std::vector<BoundaryEdge> edges_;
  std::vector<BoundaryRing> rings_;
  std::vector<int> by_xy_;  // node ids sorted by (x, y), for find_node
};

/// The side of a directed line through node v that the obstacle wedge (prev, next) at v lies on,
/// for a line that does not point strictly into the wedge (so the wedge lies in one closed half):
/// +1 left, -1 right. `side(p)` is the exact orientation of point p against the line; for a
/// straight wedge along the line (both rays on it), the wedge is the half-plane left of
/// v -> prev, so left exactly when `ahead(prev)`: prev lies ahead of v along the line. Shared by
/// the visibility graph's closed pinches and the navigation mesh's bends.
template <class Side, class Ahead>
int wedge_side(int prev, int next, const Side& side, const Ahead& ahead) {
  int s = side(prev);
  if (s == 0) s = side(next);
  if (s == 0) s = ahead(prev) ? 1 : -1;
  return s;
}

/// Fills every node's `turns` from its wedges (exact).
void compute_turns(std::vector<BoundaryNode>& nodes);

}  // namespace cspace::detail
