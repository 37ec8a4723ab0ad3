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

double length(const CPoint& a, const CPoint& b) { return std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b))); }

}  // namespace

void BugWorld::build_rings() {
  for (std::size_t r = 0; r < boundary_.rings().size(); ++r) {
    const BoundaryRing& ring = boundary_.rings()[r];
    BugRing out;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const int node = ring.nodes[i];
      out.v.push_back(boundary_.node(node).exact);
      if (boundary_.node(node).wedges.size() > 1) shared_[node].emplace_back(r, i);
    }
    for (std::size_t i = 0; i < out.size(); ++i) out.perimeter += length(out.v[i], out.at(i + 1));
    vertex_count_ += out.size();
    rings_.push_back(std::move(out));
  }
}

BugWorld::BugWorld(const Boundary& boundary, const std::vector<std::size_t>& ring_obstacle) : boundary_(boundary) {
  build_rings();
  CSPACE_ASSERT(ring_obstacle.size() == rings_.size(), "one obstacle per ring");
  for (std::size_t r = 0; r < rings_.size(); ++r) {
    rings_[r].obstacle = ring_obstacle[r];
    if (obstacle_perimeters_.size() <= ring_obstacle[r]) obstacle_perimeters_.resize(ring_obstacle[r] + 1, 0.0);
    obstacle_perimeters_[ring_obstacle[r]] += rings_[r].perimeter;
  }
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
      obstacle_perimeters_.push_back(rings_[r].perimeter);
    }
    return;
  }
  // Otherwise the pieces of (a box around everything) minus the free region; each ring lies on
  // the boundary of exactly one, found by a point inside its first edge.
  CGAL::Bbox_2 box = rings_.front().v.front().bbox();
  for (const BugRing& r : rings_) {
    for (const CPoint& v : r.v) box += v.bbox();
  }
  const ExactBox2 big{{Decimal::from_double(std::floor(box.xmin()) - 1), Decimal::from_double(std::floor(box.ymin()) - 1)},
                      {Decimal::from_double(std::ceil(box.xmax()) + 1), Decimal::from_double(std::ceil(box.ymax()) + 1)}};
  const Region outside = Region::box(big).subtracted(free);
  const auto& pieces = outside.impl().polygons;
  obstacle_perimeters_.assign(pieces.size(), 0.0);
  for (BugRing& r : rings_) {
    const CPoint probe = CGAL::midpoint(r.v[0], r.v[1]);
    bool assigned = false;
    for (std::size_t k = 0; k < pieces.size() && !assigned; ++k) {
      bool on = pieces[k].outer_boundary().bounded_side(probe) == CGAL::ON_BOUNDARY;
      for (auto h = pieces[k].holes_begin(); h != pieces[k].holes_end() && !on; ++h) {
        on = h->bounded_side(probe) == CGAL::ON_BOUNDARY;
      }
      if (on) {
        r.obstacle = k;
        obstacle_perimeters_[k] += r.perimeter;
        assigned = true;
      }
    }
    CSPACE_ASSERT(assigned, "every boundary ring bounds a piece of the outside");
  }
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
