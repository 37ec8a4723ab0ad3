// SPDX-License-Identifier: MIT
// Exact validity checks and point location for polygons (CGAL predicates).
#include <cspace/error.hpp>
#include <cspace/polygon.hpp>

#include "detail/cgal.hpp"
#include "geometry/defects.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <set>
#include <type_traits>

namespace cspace {
namespace {

using detail::CPoint;
using detail::CPolygon;
using detail::CSegment;

// Above this size a non-simple polygon is reported without naming the crossing edges, so a
// hostile million-vertex input cannot make the error path quadratic.
constexpr std::size_t kMaxLocateVertices = 20000;

std::string edge_name(std::size_t i, std::size_t n) {
  return "edge " + std::to_string(i + 1) + " (vertices " + std::to_string(i + 1) + "-" +
         std::to_string((i + 1) % n + 1) + ")";
}

// Do the closed edges i and j of a ring meet anywhere they should not? Adjacent edges may only
// share their common vertex.
bool edges_conflict(const std::vector<CPoint>& p, std::size_t i, std::size_t j) {
  const std::size_t n = p.size();
  const CSegment a(p[i], p[(i + 1) % n]);
  const CSegment b(p[j], p[(j + 1) % n]);
  const bool adjacent = (i + 1) % n == j || (j + 1) % n == i;
  if (!adjacent) return CGAL::do_intersect(a, b);
  // Sharing one vertex is fine; folding back along the same line is not.
  const CPoint& shared = (i + 1) % n == j ? a.target() : a.source();
  const CPoint& other_a = (i + 1) % n == j ? a.source() : a.target();
  const CPoint& other_b = (i + 1) % n == j ? b.target() : b.source();
  if (!CGAL::collinear(other_a, shared, other_b)) return false;
  // Collinear: they overlap when both far ends lie on the same side of the shared vertex.
  return CGAL::collinear_are_ordered_along_line(shared, other_a, other_b) ||
         CGAL::collinear_are_ordered_along_line(shared, other_b, other_a);
}

std::optional<PolygonDefect> locate_crossing(const std::vector<CPoint>& p, std::size_t ring) {
  const std::size_t n = p.size();
  if (n > kMaxLocateVertices) {
    return PolygonDefect{PolygonDefect::Kind::self_intersection, 0, ring,
                         "is not simple: two of its " + std::to_string(n) + " edges cross"};
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (edges_conflict(p, i, j)) {
        return PolygonDefect{PolygonDefect::Kind::self_intersection, i, ring,
                             "is not simple: " + edge_name(i, n) + " meets " + edge_name(j, n)};
      }
    }
  }
  // CGAL said "not simple" but no pair conflicts: cannot happen with exact predicates.
  return PolygonDefect{PolygonDefect::Kind::self_intersection, 0, ring, "is not simple"};
}

// The ring scaled by a power of ten onto integers, when each of them has at most 15 digits (so
// is exactly a double). Scaling by a positive factor keeps every orientation and order, and
// CGAL's double kernel decides its predicates exactly on double input without allocating: the
// same answers as the exact kernel, at a fraction of the time and memory (a million-vertex
// ring in well under a second). Empty when some coordinate does not fit.
std::vector<CGAL::Epick::Point_2> scaled_to_integers(const std::vector<ExactPoint2>& v) {
  std::int64_t low = INT_MAX;
  for (const ExactPoint2& q : v) {
    for (const Decimal* d : {&q.x, &q.y}) {
      if (d->sign() != 0) low = std::min<std::int64_t>(low, d->exponent());
    }
  }
  bool fits = true;
  auto scaled = [&](const Decimal& d) {
    if (d.sign() == 0) return 0.0;
    const std::int64_t zeros = d.exponent() - low;
    if (static_cast<std::int64_t>(d.digits().size()) + zeros > 15) {
      fits = false;
      return 0.0;
    }
    std::int64_t m = 0;
    for (char c : d.digits()) m = 10 * m + (c - '0');
    for (std::int64_t k = 0; k < zeros; ++k) m *= 10;
    return static_cast<double>(d.sign() * m);  // |m| < 10^15 < 2^53: exact
  };
  std::vector<CGAL::Epick::Point_2> points;
  points.reserve(v.size());
  for (const ExactPoint2& q : v) {
    const double x = scaled(q.x), y = scaled(q.y);
    if (!fits) return {};
    points.emplace_back(x, y);
  }
  return points;
}

// Zero area (every vertex on one line) or not simple, decided by the points' kernel.
template <class Point>
std::optional<PolygonDefect::Kind> shape_defect(const std::vector<Point>& p) {
  bool all_collinear = true;
  for (std::size_t i = 2; i < p.size() && all_collinear; ++i) all_collinear = CGAL::collinear(p[0], p[1], p[i]);
  if (all_collinear) return PolygonDefect::Kind::zero_area;
  if (!CGAL::is_simple_2(p.begin(), p.end())) return PolygonDefect::Kind::self_intersection;
  return std::nullopt;
}

}  // namespace

std::optional<PolygonDefect> detail::ring_defect(const Polygon& polygon, std::size_t ring) {
  using Kind = PolygonDefect::Kind;
  const auto& v = polygon.vertices;
  const std::size_t n = v.size();
  const std::string prefix = ring == 0 ? "" : "hole " + std::to_string(ring) + " ";
  {
    std::set<std::pair<std::string, std::string>> distinct;
    for (const ExactPoint2& p : v) {
      distinct.emplace(p.x.to_string(), p.y.to_string());
      if (distinct.size() >= 3) break;
    }
    if (distinct.size() < 3) {
      return PolygonDefect{Kind::too_few_vertices, 0, ring,
                           prefix + "has " + std::to_string(distinct.size()) +
                               " distinct vertices; a polygon needs at least 3"};
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!within_coordinate_range(v[i].x) || !within_coordinate_range(v[i].y)) {
      return PolygonDefect{Kind::out_of_range, i, ring,
                           prefix + "vertex " + std::to_string(i + 1) + " has a coordinate beyond ±1e100"};
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (v[i] == v[(i + 1) % n]) {
      return PolygonDefect{Kind::repeated_vertex, (i + 1) % n, ring,
                           prefix + "repeats vertex " + std::to_string(i + 1) + " as vertex " +
                               std::to_string((i + 1) % n + 1)};
    }
  }
  const std::vector<CGAL::Epick::Point_2> integers = scaled_to_integers(v);
  std::vector<CPoint> p;
  std::optional<Kind> kind;
  if (!integers.empty()) {
    kind = shape_defect(integers);
  } else {
    p.reserve(n);
    for (const ExactPoint2& q : v) p.push_back(detail::to_cgal(q));
    kind = shape_defect(p);
  }
  if (kind == Kind::zero_area) {
    return PolygonDefect{Kind::zero_area, 0, ring, prefix + "has zero area: all vertices on one line"};
  }
  if (kind == Kind::self_intersection) {
    if (p.empty()) {
      for (const ExactPoint2& q : v) p.push_back(detail::to_cgal(q));
    }
    auto d = locate_crossing(p, ring);
    d->message = prefix + d->message;
    return d;
  }
  return std::nullopt;
}

namespace {

// How the rings of a polygon with holes (each one simple) sit together, by one plane sweep in
// O(N log N) for N vertices in all (Shamos and Hoey 1976 for "do any two meet", extended to the
// nesting forest): the sweep line moves in (x, y) order, the edges it crosses are kept ordered
// from bottom to top, and every pair of edges of different rings that becomes adjacent is
// tested for a common point. With no contact the order stays valid, so the edge just below a
// ring's leftmost vertex tells which ring directly encloses it.
template <class P>
class RingSweep {
 public:
  using Segment = typename CGAL::Kernel_traits<P>::Kernel::Segment_2;

  explicit RingSweep(const std::vector<std::vector<P>>& rings) : rings_(rings) {}

  // A defect (hole_outside / holes_overlap at the later ring) or nothing.
  std::optional<PolygonDefect> run() {
    build_edges();
    std::vector<Event> events;
    for (std::size_t r = 0; r < rings_.size(); ++r) {
      for (std::size_t i = 0; i < rings_[r].size(); ++i) events.push_back({&rings_[r][i], r, i});
    }
    std::sort(events.begin(), events.end(),
              [](const Event& a, const Event& b) { return CGAL::compare_xy(*a.point, *b.point) == CGAL::SMALLER; });
    parent_.assign(rings_.size(), -1);
    where_.resize(edges_.size());
    Status status(Below{this});
    for (std::size_t first = 0; first < events.size();) {
      std::size_t last = first + 1;
      while (last < events.size() && *events[last].point == *events[first].point) ++last;
      // Two rings through one point touch there.
      for (std::size_t k = first + 1; k < last; ++k) {
        if (events[k].ring != events[first].ring) {
          const Event& later = events[k].ring > events[first].ring ? events[k] : events[first];
          return contact(std::min(events[k].ring, events[first].ring), later.ring, later.index);
        }
      }
      // Edges ending here leave; their neighbours become adjacent.
      for (std::size_t k = first; k < last; ++k) {
        for (std::size_t e : incident(events[k])) {
          if (edges_[e].right != events[k].point) continue;
          auto it = where_[e];
          auto above = std::next(it);
          const bool has_below = it != status.begin();
          auto below = has_below ? std::prev(it) : status.end();
          status.erase(it);
          if (has_below && above != status.end()) {
            if (auto d = test(*below, *above)) return d;
          }
        }
      }
      // Edges starting here enter, and are tested against their neighbours.
      for (std::size_t k = first; k < last; ++k) {
        for (std::size_t e : incident(events[k])) {
          if (edges_[e].left != events[k].point) continue;
          auto it = status.insert(e).first;
          where_[e] = it;
          if (it != status.begin()) {
            if (auto d = test(*std::prev(it), e)) return d;
          }
          if (std::next(it) != status.end()) {
            if (auto d = test(e, *std::next(it))) return d;
          }
        }
      }
      // A ring's leftmost vertex: the edge just below it says which ring encloses it.
      for (std::size_t k = first; k < last; ++k) {
        const std::size_t r = events[k].ring;
        if (events[k].index != leftmost_[r]) continue;
        auto it = status.lower_bound(Probe{events[k].point});
        if (it == status.begin()) continue;  // nothing below: outside every ring
        const Edge& below = edges_[*std::prev(it)];
        parent_[r] = below.interior_above ? static_cast<int>(below.ring) : parent_[below.ring];
      }
      first = last;
    }
    for (std::size_t h = 1; h < rings_.size(); ++h) {
      if (parent_[h] == 0) continue;
      if (parent_[h] < 0) {
        return PolygonDefect{PolygonDefect::Kind::hole_outside, 0, h,
                             "hole " + std::to_string(h) + " is not strictly inside the outer boundary"};
      }
      return PolygonDefect{PolygonDefect::Kind::holes_overlap, 0, h,
                           "hole " + std::to_string(h) + " lies inside hole " + std::to_string(parent_[h])};
    }
    return std::nullopt;
  }

 private:
  struct Edge {
    const P* left;   // the (x, y)-smaller end
    const P* right;
    std::size_t ring, index;  // edge `index` runs from vertex index to index + 1
    bool interior_above;      // the ring's inside lies above the edge
  };
  struct Event {
    const P* point;
    std::size_t ring, index;
  };
  struct Probe {
    const P* point;
  };
  // Bottom to top along the sweep line; edges in the set never cross (a crossing stops the sweep).
  struct Below {
    using is_transparent = void;
    const RingSweep* sweep;
    bool operator()(std::size_t a, std::size_t b) const { return sweep->below(a, b); }
    // Edge a lies below the point (the point is strictly left of a, directed left to right).
    bool operator()(std::size_t a, const Probe& p) const {
      const Edge& e = sweep->edges_[a];
      return CGAL::orientation(*e.left, *e.right, *p.point) == CGAL::LEFT_TURN;
    }
  };
  using Status = std::set<std::size_t, Below>;

  void build_edges() {
    leftmost_.assign(rings_.size(), 0);
    for (std::size_t r = 0; r < rings_.size(); ++r) {
      const std::vector<P>& ring = rings_[r];
      const std::size_t n = ring.size();
      std::size_t low = 0;
      for (std::size_t i = 1; i < n; ++i) {
        if (CGAL::compare_xy(ring[i], ring[low]) == CGAL::SMALLER) low = i;
      }
      leftmost_[r] = low;
      // The turn at the leftmost vertex is the ring's orientation (it is never straight there).
      const bool ccw = CGAL::orientation(ring[(low + n - 1) % n], ring[low], ring[(low + 1) % n]) == CGAL::LEFT_TURN;
      for (std::size_t i = 0; i < n; ++i) {
        const P* a = &ring[i];
        const P* b = &ring[(i + 1) % n];
        const bool forward = CGAL::compare_xy(*a, *b) == CGAL::SMALLER;  // runs left to right
        edges_.push_back({forward ? a : b, forward ? b : a, r, i, forward == ccw});
      }
    }
    first_edge_.assign(rings_.size() + 1, 0);
    for (std::size_t r = 0; r < rings_.size(); ++r) first_edge_[r + 1] = first_edge_[r] + rings_[r].size();
  }

  // The two edges at a vertex: the one leaving it and the one arriving.
  std::array<std::size_t, 2> incident(const Event& v) const {
    const std::size_t n = rings_[v.ring].size();
    return {first_edge_[v.ring] + v.index, first_edge_[v.ring] + (v.index + n - 1) % n};
  }

  bool below(std::size_t i, std::size_t j) const {
    if (i == j) return false;
    const Edge& a = edges_[i];
    const Edge& b = edges_[j];
    const CGAL::Comparison_result c = CGAL::compare_xy(*a.left, *b.left);
    if (c == CGAL::EQUAL) return CGAL::orientation(*a.left, *a.right, *b.right) == CGAL::LEFT_TURN;
    // The edge that starts later is placed against the line of the other.
    const Edge& early = c == CGAL::SMALLER ? a : b;
    const Edge& late = c == CGAL::SMALLER ? b : a;
    CGAL::Orientation o = CGAL::orientation(*early.left, *early.right, *late.left);
    if (o == CGAL::COLLINEAR) o = CGAL::orientation(*early.left, *early.right, *late.right);
    const bool late_above = o == CGAL::LEFT_TURN;
    return c == CGAL::SMALLER ? late_above : !late_above;
  }

  std::optional<PolygonDefect> test(std::size_t i, std::size_t j) const {
    const Edge& a = edges_[i];
    const Edge& b = edges_[j];
    if (a.ring == b.ring) return std::nullopt;  // each ring is simple on its own
    if (!CGAL::do_intersect(Segment(*a.left, *a.right), Segment(*b.left, *b.right))) return std::nullopt;
    const Edge& later = a.ring > b.ring ? a : b;
    return contact(std::min(a.ring, b.ring), later.ring, later.index);
  }

  static PolygonDefect contact(std::size_t earlier, std::size_t later, std::size_t vertex) {
    if (earlier == 0) {
      return {PolygonDefect::Kind::hole_outside, vertex, later,
              "hole " + std::to_string(later) + " is not strictly inside the outer boundary"};
    }
    return {PolygonDefect::Kind::holes_overlap, vertex, later,
            "hole " + std::to_string(later) + " meets hole " + std::to_string(earlier)};
  }

  const std::vector<std::vector<P>>& rings_;
  std::vector<Edge> edges_;
  std::vector<std::size_t> first_edge_, leftmost_;
  std::vector<int> parent_;
  std::vector<typename Status::iterator> where_;
};

}  // namespace

// The rings as points of one kernel: scaled integers in CGAL's double kernel when every
// coordinate of every ring fits (exact, and fast), else the exact kernel.
std::optional<PolygonDefect> detail::rings_defect(const PolygonWithHoles& polygon) {
  std::vector<ExactPoint2> all(polygon.outer.vertices);
  for (const Polygon& h : polygon.holes) all.insert(all.end(), h.vertices.begin(), h.vertices.end());
  const std::vector<CGAL::Epick::Point_2> integers = scaled_to_integers(all);
  auto split = [&](const auto& points) {
    using P = typename std::decay_t<decltype(points)>::value_type;
    std::vector<std::vector<P>> rings;
    std::size_t at = 0;
    for (std::size_t r = 0; r <= polygon.holes.size(); ++r) {
      const std::size_t n = r == 0 ? polygon.outer.vertices.size() : polygon.holes[r - 1].vertices.size();
      rings.emplace_back(points.begin() + static_cast<std::ptrdiff_t>(at), points.begin() + static_cast<std::ptrdiff_t>(at + n));
      at += n;
    }
    return rings;
  };
  if (!integers.empty()) {
    const auto rings = split(integers);
    return RingSweep<CGAL::Epick::Point_2>(rings).run();
  }
  std::vector<CPoint> exact;
  exact.reserve(all.size());
  for (const ExactPoint2& q : all) exact.push_back(detail::to_cgal(q));
  const auto rings = split(exact);
  return RingSweep<CPoint>(rings).run();
}

std::optional<PolygonDefect> find_defect(const Polygon& polygon) { return detail::ring_defect(polygon, 0); }

std::optional<PolygonDefect> find_defect(const PolygonWithHoles& polygon) {
  if (auto d = detail::ring_defect(polygon.outer, 0)) return d;
  for (std::size_t h = 0; h < polygon.holes.size(); ++h) {
    if (auto d = detail::ring_defect(polygon.holes[h], h + 1)) return d;
  }
  if (polygon.holes.empty()) return std::nullopt;
  return detail::rings_defect(polygon);
}

void validate(const PolygonWithHoles& polygon, std::string_view name) {
  if (auto d = find_defect(polygon)) {
    throw InvalidArgument("polygon '" + std::string(name) + "' " + d->message);
  }
}

PointSide locate_point(const Polygon& polygon, const ExactPoint2& p) {
  return locate_point(PolygonWithHoles{polygon, {}}, p);
}

PointSide locate_point(const PolygonWithHoles& polygon, const ExactPoint2& p) {
  switch (detail::bounded_side(detail::to_cgal(polygon), detail::to_cgal(p))) {
    case CGAL::ON_BOUNDED_SIDE: return PointSide::inside;
    case CGAL::ON_BOUNDARY: return PointSide::boundary;
    case CGAL::ON_UNBOUNDED_SIDE: break;
  }
  return PointSide::outside;
}

}  // namespace cspace
