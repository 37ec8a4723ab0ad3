// SPDX-License-Identifier: MIT
// The free region's boundary: nodes, directed edges, rings, wedges, point location.
#include "boundary/boundary.hpp"

#include "detail/region_impl.hpp"

#include <algorithm>
#include <map>

namespace cspace::detail {

Boundary::Boundary(const Region& free) {
  // One node per distinct point; a point the boundary passes twice (two obstacles meeting at a
  // vertex) gets two wedges.
  std::map<CPoint, int, Kernel::Less_xy_2> ids;
  auto id_of = [&](const CPoint& p) {
    auto [it, inserted] = ids.emplace(p, static_cast<int>(nodes_.size()));
    if (inserted) {
      BoundaryNode n;
      static_cast<ExactNode&>(n) = make_node(p);
      nodes_.push_back(std::move(n));
    }
    return it->second;
  };
  auto add_ring = [&](const CPolygon& polygon, int component) {
    BoundaryRing ring;
    ring.component = component;
    for (const CPoint& p : polygon.container()) ring.nodes.push_back(id_of(p));
    const std::size_t m = ring.nodes.size();
    const int r = static_cast<int>(rings_.size());
    for (std::size_t i = 0; i < m; ++i) {
      const int a = ring.nodes[i], b = ring.nodes[(i + 1) % m];
      const int e = static_cast<int>(edges_.size());
      edges_.push_back({a, b, r, static_cast<int>(i)});
      ring.edges.push_back(e);
      nodes_[static_cast<std::size_t>(a)].edges.push_back(e);
      nodes_[static_cast<std::size_t>(b)].edges.push_back(e);
      nodes_[static_cast<std::size_t>(b)].wedges.emplace_back(a, ring.nodes[(i + 2) % m]);
    }
    rings_.push_back(std::move(ring));
  };
  // At most one node per ring vertex: reserved, so the nodes are not copied while they grow
  // (on a 33,000-vertex map the doubling's copies were a third of the build's peak memory).
  std::size_t vertices = 0, rings = 0;
  for (const auto& p : free.impl().polygons) {
    vertices += p.outer_boundary().size();
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) vertices += h->size();
    rings += 1 + p.number_of_holes();
  }
  nodes_.reserve(vertices);
  edges_.reserve(vertices);
  rings_.reserve(rings);
  int component = 0;
  for (const auto& p : free.impl().polygons) {
    add_ring(p.outer_boundary(), component);  // counter-clockwise: the region on the left
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) add_ring(*h, component);  // clockwise
    ++component;
  }
  compute_turns(nodes_);
  by_xy_.reserve(ids.size());
  for (const auto& entry : ids) by_xy_.push_back(entry.second);  // the map iterates in (x, y) order
}

int Boundary::find_node(const CPoint& p) const {
  const auto it = std::lower_bound(by_xy_.begin(), by_xy_.end(), p, [&](int v, const CPoint& q) {
    return CGAL::compare_xy(node(v).exact, q) == CGAL::SMALLER;
  });
  return it != by_xy_.end() && node(*it).exact == p ? *it : -1;
}

Location Boundary::locate(const CPoint& p) const {
  const int v = find_node(p);
  if (v >= 0) return {Location::Kind::vertex, v};
  bool inside = false;
  const CGAL::Bbox_2 box = p.bbox();
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    const ExactNode& a = node(edges_[e].a);
    const ExactNode& b = node(edges_[e].b);
    // Doubles rule most edges out: the point's y is beyond the edge's, or it lies right of both ends.
    const double ylo = std::min(a.y, b.y) - a.err - b.err, yhi = std::max(a.y, b.y) + a.err + b.err;
    if (box.ymax() < ylo || box.ymin() > yhi) continue;
    if (box.xmin() > std::max(a.x, b.x) + a.err + b.err) continue;
    const CGAL::Orientation o = CGAL::orientation(a.exact, b.exact, p);
    if (o == CGAL::COLLINEAR && CGAL::collinear_are_strictly_ordered_along_line(a.exact, p, b.exact)) {
      return {Location::Kind::edge, static_cast<int>(e)};
    }
    // A crossing of the ray from p towards +x, counting an edge's lower end and not its upper.
    const bool a_above = CGAL::compare_y(a.exact, p) == CGAL::LARGER;
    const bool b_above = CGAL::compare_y(b.exact, p) == CGAL::LARGER;
    if (a_above == b_above) continue;
    if ((o == CGAL::LEFT_TURN) == b_above) inside = !inside;  // upward edge with p on its left, or downward on its right
  }
  return {inside ? Location::Kind::interior : Location::Kind::exterior, -1};
}

std::vector<std::pair<int, int>> Boundary::wedges_at(const Location& where) const {
  switch (where.kind) {
    case Location::Kind::vertex: return node(where.index).wedges;
    case Location::Kind::edge: return {{edge(where.index).a, edge(where.index).b}};
    default: return {};
  }
}

bool Boundary::enters_exterior(const CPoint& p, const std::vector<std::pair<int, int>>& wedges,
                               const CPoint& toward) const {
  for (const auto& [prev, next] : wedges) {
    const CPoint& a = node(prev).exact;
    const CPoint& b = node(next).exact;
    // The outside runs counter-clockwise from a − p to b − p.
    const CGAL::Orientation ab = CGAL::orientation(p, a, b);
    const bool ad = CGAL::orientation(p, a, toward) == CGAL::LEFT_TURN;
    const bool db = CGAL::orientation(p, toward, b) == CGAL::LEFT_TURN;
    const bool inside = ab == CGAL::LEFT_TURN ? (ad && db) : ab == CGAL::RIGHT_TURN ? (ad || db) : ad;
    if (inside) return true;
  }
  return false;
}

void compute_turns(std::vector<BoundaryNode>& nodes) {
  for (BoundaryNode& v : nodes) {
    v.turns.clear();
    for (const auto& [prev, next] : v.wedges) {
      // orientation(v, prev, next) > 0: the outside's wedge from prev − v to next − v is convex.
      const CGAL::Orientation o =
          CGAL::orientation(v.exact, nodes[static_cast<std::size_t>(prev)].exact, nodes[static_cast<std::size_t>(next)].exact);
      v.turns.push_back(static_cast<signed char>(o == CGAL::LEFT_TURN ? 1 : (o == CGAL::RIGHT_TURN ? -1 : 0)));
    }
  }
}

}  // namespace cspace::detail
