// SPDX-License-Identifier: MIT
// Exact validity checks for polygons and scenes (CGAL Epeck predicates).
#include <cspace/error.hpp>
#include <cspace/polygon.hpp>
#include <cspace/scene.hpp>

#include "detail/cgal.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <set>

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

std::optional<PolygonDefect> ring_defect(const Polygon& polygon, std::size_t ring) {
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

bool segments_meet(const CPolygon& a, const CPolygon& b, std::size_t* edge_of_a) {
  for (auto ea = a.edges_begin(); ea != a.edges_end(); ++ea) {
    const auto box_a = ea->bbox();
    for (auto eb = b.edges_begin(); eb != b.edges_end(); ++eb) {
      if (CGAL::do_overlap(box_a, eb->bbox()) && CGAL::do_intersect(*ea, *eb)) {
        *edge_of_a = static_cast<std::size_t>(ea - a.edges_begin());
        return true;
      }
    }
  }
  return false;
}

}  // namespace

std::optional<PolygonDefect> find_defect(const Polygon& polygon) { return ring_defect(polygon, 0); }

std::optional<PolygonDefect> find_defect(const PolygonWithHoles& polygon) {
  using Kind = PolygonDefect::Kind;
  if (auto d = ring_defect(polygon.outer, 0)) return d;
  for (std::size_t h = 0; h < polygon.holes.size(); ++h) {
    if (auto d = ring_defect(polygon.holes[h], h + 1)) return d;
  }
  if (polygon.holes.empty()) return std::nullopt;
  const CPolygon outer = detail::to_cgal(polygon.outer);
  std::vector<CPolygon> holes;
  for (const Polygon& h : polygon.holes) holes.push_back(detail::to_cgal(h));
  for (std::size_t h = 0; h < holes.size(); ++h) {
    const std::string name = "hole " + std::to_string(h + 1);
    std::size_t edge = 0;
    if (segments_meet(holes[h], outer, &edge) ||
        outer.bounded_side(holes[h].vertex(0)) != CGAL::ON_BOUNDED_SIDE) {
      return PolygonDefect{Kind::hole_outside, edge, h + 1,
                           name + " is not strictly inside the outer boundary"};
    }
    for (std::size_t k = 0; k < h; ++k) {
      if (segments_meet(holes[h], holes[k], &edge) ||
          holes[k].bounded_side(holes[h].vertex(0)) != CGAL::ON_UNBOUNDED_SIDE ||
          holes[h].bounded_side(holes[k].vertex(0)) != CGAL::ON_UNBOUNDED_SIDE) {
        return PolygonDefect{Kind::holes_overlap, edge, h + 1,
                             name + " meets hole " + std::to_string(k + 1)};
      }
    }
  }
  return std::nullopt;
}

void validate(const PolygonWithHoles& polygon, std::string_view name) {
  if (auto d = find_defect(polygon)) {
    throw InvalidArgument("polygon '" + std::string(name) + "' " + d->message);
  }
}

PlacementProblem check_placement(const Scene& scene, const ExactPoint2& p, std::size_t* obstacle) {
  if (scene.bounds) {
    const ExactBox2& b = *scene.bounds;
    if (p.x < b.min.x || p.x > b.max.x || p.y < b.min.y || p.y > b.max.y) {
      return PlacementProblem::outside_bounds;
    }
  }
  const CPoint q = detail::to_cgal(p);
  if (!scene.enclosures.empty()) {
    const bool inside_any =
        std::any_of(scene.enclosures.begin(), scene.enclosures.end(), [&](const Polygon& e) {
          return detail::to_cgal(e).bounded_side(q) != CGAL::ON_UNBOUNDED_SIDE;
        });
    if (!inside_any) return PlacementProblem::outside_enclosures;
  }
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    const PolygonWithHoles& shape = scene.obstacles[i].shape;
    if (detail::to_cgal(shape.outer).bounded_side(q) != CGAL::ON_BOUNDED_SIDE) continue;
    const bool in_hole = std::any_of(shape.holes.begin(), shape.holes.end(), [&](const Polygon& h) {
      return detail::to_cgal(h).bounded_side(q) != CGAL::ON_UNBOUNDED_SIDE;
    });
    if (in_hole) continue;
    if (obstacle) *obstacle = i;
    return PlacementProblem::inside_obstacle;
  }
  return PlacementProblem::none;
}

}  // namespace cspace
