// SPDX-License-Identifier: MIT
// The Bug world on the shared boundary.
#include "bug/world.hpp"

#include "detail/assert.hpp"
#include "detail/region_impl.hpp"

#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>

namespace cspace::detail {
namespace {

mpq_class squared_length(const CPoint& a, const CPoint& b) { return mpq_class(CGAL::exact(CGAL::squared_distance(a, b))); }

}  // namespace

void BugWorld::add_perimeter_terms(std::size_t k, const mpq_class& weight, std::vector<RootTerm>& terms) const {
  for (std::size_t r : obstacle_rings_.at(k)) {
    for (const mpq_class& s : rings_[r].squares) terms.push_back({weight, s});
  }
}

// Each obstacle's perimeter from its rings' exact edge lengths (after the rings are assigned).
void BugWorld::sum_perimeters() {
  obstacle_perimeters_.assign(obstacle_rings_.size(), 0.0);
  for (std::size_t k = 0; k < obstacle_rings_.size(); ++k) {
    std::vector<RootTerm> terms;
    add_perimeter_terms(k, 1, terms);
    obstacle_perimeters_[k] = nearest_root_sum(terms);
  }
}

void BugWorld::build_rings() {
  for (std::size_t r = 0; r < boundary_.rings().size(); ++r) {
    const BoundaryRing& ring = boundary_.rings()[r];
    BugRing out;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const int node = ring.nodes[i];
      out.v.push_back(boundary_.node(node).exact);
      if (boundary_.node(node).wedges.size() > 1) shared_[node].emplace_back(r, i);
    }
    std::vector<RootTerm> terms;
    for (std::size_t i = 0; i < out.size(); ++i) {
      out.squares.push_back(squared_length(out.v[i], out.at(i + 1)));
      terms.push_back({1, out.squares.back()});
    }
    out.perimeter = nearest_root_sum(terms);
    vertex_count_ += out.size();
    rings_.push_back(std::move(out));
  }
}

BugWorld::BugWorld(const Boundary& boundary, const std::vector<std::size_t>& ring_obstacle) : boundary_(boundary) {
  build_rings();
  CSPACE_ASSERT(ring_obstacle.size() == rings_.size(), "one obstacle per ring");
  for (std::size_t r = 0; r < rings_.size(); ++r) {
    rings_[r].obstacle = ring_obstacle[r];
    if (obstacle_rings_.size() <= ring_obstacle[r]) obstacle_rings_.resize(ring_obstacle[r] + 1);
    obstacle_rings_[ring_obstacle[r]].push_back(r);
  }
  sum_perimeters();
}

BugWorld::BugWorld(const Boundary& boundary, const Region& free) : boundary_(boundary) {
  build_rings();
  if (rings_.empty()) return;
  // The common case without a Boolean operation (CGAL's difference is slow for a hole with very
  // many concavities): a free region of one polygon whose rings share no point. Then the outside
  // has one piece beyond the outer boundary and one inside each hole.
  if (free.impl().polygons.size() == 1 && shared_.empty()) {
    for (std::size_t r = 0; r < rings_.size(); ++r) {
      rings_[r].obstacle = r;
      obstacle_rings_.push_back({r});
    }
    sum_perimeters();
    return;
  }
  // Otherwise the pieces of (a box around everything) minus the free region; each ring lies on
  // the boundary of exactly one, found by a point inside its first edge.
  CGAL::Bbox_2 box = rings_.front().v.front().bbox();
  for (const BugRing& r : rings_) {
    for (const CPoint& v : r.v) box += v.bbox();
  }
  // The margin of 1 added exactly (as decimals): in doubles it rounds away beyond 2^53, and the
  // box's side would lie on the free region's.
  const Decimal one(1);
  const ExactBox2 big{{Decimal::from_double(std::floor(box.xmin())) - one, Decimal::from_double(std::floor(box.ymin())) - one},
                      {Decimal::from_double(std::ceil(box.xmax())) + one, Decimal::from_double(std::ceil(box.ymax())) + one}};
  const Region outside = Region::box(big).subtracted(free);
  const auto& pieces = outside.impl().polygons;
  obstacle_rings_.assign(pieces.size(), {});
  for (std::size_t ri = 0; ri < rings_.size(); ++ri) {
    BugRing& r = rings_[ri];
    const CPoint probe = CGAL::midpoint(r.v[0], r.v[1]);
    bool assigned = false;
    for (std::size_t k = 0; k < pieces.size() && !assigned; ++k) {
      bool on = pieces[k].outer_boundary().bounded_side(probe) == CGAL::ON_BOUNDARY;
      for (auto h = pieces[k].holes_begin(); h != pieces[k].holes_end() && !on; ++h) {
        on = h->bounded_side(probe) == CGAL::ON_BOUNDARY;
      }
      if (on) {
        r.obstacle = k;
        obstacle_rings_[k].push_back(ri);
        assigned = true;
      }
    }
    CSPACE_ASSERT(assigned, "every boundary ring bounds a piece of the outside");
  }
  sum_perimeters();
}

const std::vector<std::pair<std::size_t, std::size_t>>* BugWorld::occurrences(const CPoint& p) const {
  if (shared_.empty()) return nullptr;
  const int node = boundary_.find_node(p);
  const auto it = shared_.find(node);
  return it == shared_.end() ? nullptr : &it->second;
}

std::vector<BugWedge> BugWorld::wedges(const CPoint& q) const {
  std::vector<BugWedge> out;
  const Location where = boundary_.locate(q);
  if (where.kind == Location::Kind::edge) {
    const BoundaryEdge& e = boundary_.edge(where.index);
    const BugRing& ring = rings_[static_cast<std::size_t>(e.ring)];
    const std::size_t i = static_cast<std::size_t>(e.index);
    out.push_back({static_cast<std::size_t>(e.ring), i, true, ring.v[i], ring.at(i + 1)});
  } else if (where.kind == Location::Kind::vertex) {
    // Every pass of the boundary through the vertex, in ring order.
    for (std::size_t r = 0; r < rings_.size(); ++r) {
      const BoundaryRing& ring = boundary_.rings()[r];
      const std::size_t n = ring.size();
      for (std::size_t i = 0; i < n; ++i) {
        if (ring.nodes[i] == where.index) out.push_back({r, i, false, rings_[r].at(i + n - 1), rings_[r].at(i + 1)});
      }
    }
  }
  return out;
}

bool BugWorld::into_outside(const CPoint& q, const BugWedge& w, const CPoint& toward) {
  // The outside runs counter-clockwise from prev − q to next − q.
  const CGAL::Orientation ab = CGAL::orientation(q, w.prev, w.next);
  const bool ad = CGAL::orientation(q, w.prev, toward) == CGAL::LEFT_TURN;
  const bool db = CGAL::orientation(q, toward, w.next) == CGAL::LEFT_TURN;
  if (ab == CGAL::LEFT_TURN) return ad && db;
  if (ab == CGAL::RIGHT_TURN) return ad || db;
  return ad;
}

bool BugWorld::blocked(const CPoint& q, const CPoint& toward) const {
  for (const BugWedge& w : wedges(q)) {
    if (into_outside(q, w, toward)) return true;
  }
  return false;
}

std::vector<CPoint> BugWorld::breakpoints(const CPoint& a, const CPoint& b) const {
  std::vector<CPoint> pts{a, b};
  const CSegment s(a, b);
  const CGAL::Bbox_2 box = s.bbox();
  for (const BugRing& ring : rings_) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const CSegment e(ring.v[i], ring.at(i + 1));
      if (!CGAL::do_overlap(box, e.bbox()) || !CGAL::do_intersect(s, e)) continue;
      const auto x = CGAL::intersection(s, e);
      if (const CPoint* p = boost::get<CPoint>(&*x)) {
        pts.push_back(*p);
      } else if (const CSegment* t = boost::get<CSegment>(&*x)) {
        pts.push_back(t->source());
        pts.push_back(t->target());
      }
    }
  }
  std::sort(pts.begin(), pts.end(), [&](const CPoint& p, const CPoint& q) {
    return CGAL::compare_distance_to_point(a, p, q) == CGAL::SMALLER;
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  return pts;
}

}  // namespace cspace::detail
