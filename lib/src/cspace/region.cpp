// SPDX-License-Identifier: MIT
// Region: exact polygon sets on CGAL's Polygon_set_2, and exact contact classification.
#include <cspace/error.hpp>
#include <cspace/region.hpp>

#include "detail/region_impl.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/box_intersection_d.h>

#include <charconv>
#include <cstdio>
#include <iterator>
#include <limits>

namespace cspace {

using detail::CPoint;
using detail::CPolygon;
using detail::CPolygonWithHoles;
using detail::CSegment;
using detail::FT;
using PolygonSet = CGAL::Polygon_set_2<detail::Kernel>;

namespace detail {

CPolygon counterclockwise(CPolygon polygon) {
  if (polygon.size() >= 3 && polygon.is_clockwise_oriented()) polygon.reverse_orientation();
  return polygon;
}

CPolygonWithHoles oriented(CPolygonWithHoles polygon) {
  CPolygonWithHoles result(counterclockwise(polygon.outer_boundary()));
  for (auto h = polygon.holes_begin(); h != polygon.holes_end(); ++h) {
    CPolygon hole = *h;
    if (hole.is_counterclockwise_oriented()) hole.reverse_orientation();
    result.add_hole(std::move(hole));
  }
  return result;
}

Region make_region(std::vector<CPolygonWithHoles> polygons) {
  auto impl = std::make_shared<Region::Impl>();
  impl->convex = polygons.size() == 1 && polygons[0].number_of_holes() == 0 &&
                 polygons[0].outer_boundary().is_convex();
  impl->polygons = std::move(polygons);
  return Region(std::shared_ptr<const Region::Impl>(std::move(impl)));
}

}  // namespace detail

namespace {

std::vector<CPolygonWithHoles> polygons_of(const PolygonSet& set) {
  std::vector<CPolygonWithHoles> out;
  set.polygons_with_holes(std::back_inserter(out));
  return out;
}

PolygonSet set_of(const Region& region) {
  PolygonSet set;
  const auto& polygons = region.impl().polygons;
  // The polygons of a region have disjoint interiors but may touch; join is safe for both.
  if (!polygons.empty()) set.join(polygons.begin(), polygons.end());
  return set;
}

FT exact_area(const std::vector<CPolygonWithHoles>& polygons) {
  FT sum = 0;
  for (const auto& p : polygons) {
    sum += p.outer_boundary().area();
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) sum += h->area();  // holes are CW
  }
  return sum;
}

// Separating-edge test for convex polygons, both counter-clockwise: B lies in the closed
// outer half-plane of some edge of A (or the reverse) exactly when the interiors are disjoint;
// in the open half-plane exactly when the polygons are disjoint.
Contact convex_contact(const CPolygon& a, const CPolygon& b) {
  bool touching = false;
  for (const auto* pair : {&a, &b}) {
    const CPolygon& p = *pair;
    const CPolygon& q = pair == &a ? b : a;
    for (auto e = p.edges_begin(); e != p.edges_end(); ++e) {
      bool all_strict = true, all_weak = true;
      for (auto v = q.vertices_begin(); v != q.vertices_end() && all_weak; ++v) {
        const CGAL::Orientation o = CGAL::orientation(e->source(), e->target(), *v);
        if (o != CGAL::RIGHT_TURN) all_strict = false;
        if (o == CGAL::LEFT_TURN) all_weak = false;
      }
      if (all_weak && all_strict) return Contact::disjoint;
      touching = touching || all_weak;
    }
  }
  return touching ? Contact::touching : Contact::overlapping;
}

std::vector<CSegment> boundary_segments(const Region& region) {
  std::vector<CSegment> segments;
  for (const auto& p : region.impl().polygons) {
    segments.insert(segments.end(), p.outer_boundary().edges_begin(), p.outer_boundary().edges_end());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) {
      segments.insert(segments.end(), h->edges_begin(), h->edges_end());
    }
  }
  return segments;
}

// Do any boundary segments of a and b meet? Box broad phase, exact narrow phase.
bool boundaries_meet(const Region& a, const Region& b) {
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, const CSegment*>;
  const std::vector<CSegment> sa = boundary_segments(a);
  const std::vector<CSegment> sb = boundary_segments(b);
  std::vector<Box> ba, bb;
  ba.reserve(sa.size());
  bb.reserve(sb.size());
  for (const CSegment& s : sa) ba.emplace_back(s.bbox(), &s);
  for (const CSegment& s : sb) bb.emplace_back(s.bbox(), &s);
  // box_intersection_d has no early exit; an exception stops it at the first hit.
  struct Found {};
  try {
    CGAL::box_intersection_d(ba.begin(), ba.end(), bb.begin(), bb.end(),
                             [](const Box& x, const Box& y) {
                               if (CGAL::do_intersect(*x.info(), *y.info())) throw Found{};
                             });
  } catch (const Found&) {
    return true;
  }
  return false;
}

// |ring ∩ convex|, exactly: Sutherland–Hodgman clipping of the ring by each edge line of the
// counter-clockwise convex polygon, then the shoelace formula. The clipped ring may run back
// and forth along a clip line where the ring left and re-entered, but such bridges add nothing
// to the signed area, so its absolute value is the area of the intersection. O(ring · convex).
FT clipped_area(const CPolygon& ring, const CPolygon& convex) {
  std::vector<CPoint> current(ring.vertices_begin(), ring.vertices_end()), next;
  for (auto e = convex.edges_begin(); e != convex.edges_end() && !current.empty(); ++e) {
    const CPoint& a = e->source();
    const CPoint& b = e->target();
    next.clear();
    const std::size_t n = current.size();
    for (std::size_t i = 0; i < n; ++i) {
      const CPoint& p = current[i];
      const CPoint& q = current[(i + 1) % n];
      const CGAL::Orientation sp = CGAL::orientation(a, b, p), sq = CGAL::orientation(a, b, q);
      if (sp != CGAL::RIGHT_TURN) next.push_back(p);
      if (sp != CGAL::COLLINEAR && sq != CGAL::COLLINEAR && sp != sq) {
        // p + t (q - p) on the line ab, t = d(p) / (d(p) - d(q)) with d the cross product.
        const FT dp = CGAL::determinant(b.x() - a.x(), b.y() - a.y(), p.x() - a.x(), p.y() - a.y());
        const FT dq = CGAL::determinant(b.x() - a.x(), b.y() - a.y(), q.x() - a.x(), q.y() - a.y());
        const FT t = dp / (dp - dq);
        next.emplace_back(p.x() + t * (q.x() - p.x()), p.y() + t * (q.y() - p.y()));
      }
    }
    std::swap(current, next);
  }
  FT twice(0);
  for (std::size_t i = 0; i < current.size(); ++i) {
    const CPoint& p = current[i];
    const CPoint& q = current[(i + 1) % current.size()];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return CGAL::abs(twice) / 2;
}

// |region ∩ convex| for a convex polygon: outer boundaries add, holes subtract.
FT area_within_convex(const Region& region, CPolygon convex) {
  if (convex.is_clockwise_oriented()) convex.reverse_orientation();
  FT area(0);
  for (const auto& p : region.impl().polygons) {
    area += clipped_area(p.outer_boundary(), convex);
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) area -= clipped_area(*h, convex);
  }
  return area;
}

}  // namespace

Region::Region() : impl_(std::make_shared<Impl>()) {}
Region::Region(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

Region::Region(const PolygonWithHoles& polygon) {
  validate(polygon, "region");
  *this = detail::make_region({detail::oriented(detail::to_cgal(polygon))});
}

Region::Region(const Polygon& polygon) : Region(PolygonWithHoles{polygon, {}}) {}

Region Region::box(const ExactBox2& b) {
  if (b.min.x >= b.max.x || b.min.y >= b.max.y) {
    throw InvalidArgument("a box needs min < max in both axes");
  }
  return Region(make_rectangle(b.min.x, b.min.y, b.max.x - b.min.x, b.max.y - b.min.y));
}

bool Region::empty() const { return impl_->polygons.empty(); }

double Region::area() const { return detail::nearest_double(exact_area(impl_->polygons)); }

std::size_t Region::components() const { return impl_->polygons.size(); }

std::size_t Region::vertex_count() const {
  std::size_t n = 0;
  for (const auto& p : impl_->polygons) {
    n += p.outer_boundary().size();
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) n += h->size();
  }
  return n;
}

bool Region::is_convex() const { return impl_->convex; }

Box2 Region::bounding_box() const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Box2 box{{kInf, kInf}, {-kInf, -kInf}};
  for (const auto& p : impl_->polygons) {
    const CGAL::Bbox_2 b = p.outer_boundary().bbox();  // interval-based: contains the exact box
    box.min = box.min.cwiseMin(Point2(b.xmin(), b.ymin()));
    box.max = box.max.cwiseMax(Point2(b.xmax(), b.ymax()));
  }
  return box;
}

std::vector<ApproxPolygon> Region::polygons() const {
  std::vector<ApproxPolygon> out;
  auto ring = [](const CPolygon& p) {
    std::vector<Point2> points;
    points.reserve(p.size());
    for (const CPoint& v : p.container()) points.push_back(detail::to_point2(v));
    return points;
  };
  for (const auto& p : impl_->polygons) {
    ApproxPolygon a{ring(p.outer_boundary()), {}};
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) a.holes.push_back(ring(*h));
    out.push_back(std::move(a));
  }
  return out;
}

Region Region::united(const Region& other) const {
  if (empty()) return other;
  if (other.empty()) return *this;
  PolygonSet set = set_of(*this);
  set.join(set_of(other));
  return detail::make_region(polygons_of(set));
}

Region Region::intersected(const Region& other) const {
  if (empty() || other.empty()) return Region();
  PolygonSet set = set_of(*this);
  set.intersection(set_of(other));
  return detail::make_region(polygons_of(set));
}

Region Region::subtracted(const Region& other) const {
  if (empty() || other.empty()) return *this;
  PolygonSet set = set_of(*this);
  set.difference(set_of(other));
  return detail::make_region(polygons_of(set));
}

Region Region::union_of(const std::vector<Region>& regions) {
  std::vector<CPolygonWithHoles> all;
  for (const Region& r : regions) {
    all.insert(all.end(), r.impl().polygons.begin(), r.impl().polygons.end());
  }
  if (all.empty()) return Region();
  PolygonSet set;
  set.join(all.begin(), all.end());
  return detail::make_region(polygons_of(set));
}

const char* to_string(Contact contact) {
  switch (contact) {
    case Contact::disjoint: return "disjoint";
    case Contact::touching: return "touching";
    case Contact::overlapping: return "overlapping";
  }
  return "disjoint";
}

Relation relate(const Region& a, const Region& b) {
  if (a.empty() || b.empty()) return {};
  const Box2 ba = a.bounding_box(), bb = b.bounding_box();
  if ((ba.max.array() < bb.min.array()).any() || (bb.max.array() < ba.min.array()).any()) return {};
  if (a.is_convex() && b.is_convex()) {
    const CPolygon& pa = a.impl().polygons[0].outer_boundary();
    const CPolygon& pb = b.impl().polygons[0].outer_boundary();
    const Contact c = convex_contact(pa, pb);
    if (c != Contact::overlapping) return {c, 0.0};
    return {c, detail::nearest_double(area_within_convex(a, pb))};
  }
  if (a.is_convex() || b.is_convex()) {
    // One convex side (a rectangle obstacle, a convex C-obstacle): clipping the other side is
    // linear in its size, where a Boolean intersection builds the arrangement of both. The
    // interiors of two polygonal regions meet exactly when their intersection has area.
    const Region& convex = a.is_convex() ? a : b;
    const Region& other = a.is_convex() ? b : a;
    const FT area = area_within_convex(other, convex.impl().polygons[0].outer_boundary());
    if (area > 0) return {Contact::overlapping, detail::nearest_double(area)};
    return {boundaries_meet(a, b) ? Contact::touching : Contact::disjoint, 0.0};
  }
  const Region common = a.intersected(b);
  if (!common.empty()) return {Contact::overlapping, common.area()};
  return {boundaries_meet(a, b) ? Contact::touching : Contact::disjoint, 0.0};
}

std::string to_wkt(const Region& region) {
  if (region.empty()) return "POLYGON EMPTY";
  std::string out = "MULTIPOLYGON (";
  // Each coordinate as the shortest text that reads back as its double (the nearest double of
  // the exact vertex), as the apps print numbers.
  char buf[64];
  auto number = [&](double v) {
    if (v == 0) return std::string("0");
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
  };
  auto ring = [&](const std::vector<Point2>& points) {
    out += "(";
    for (std::size_t i = 0; i <= points.size(); ++i) {
      const Point2& p = points[i % points.size()];
      out += (i ? ", " : "") + number(p.x()) + " " + number(p.y());
    }
    out += ")";
  };
  bool first = true;
  for (const ApproxPolygon& p : region.polygons()) {
    out += first ? "(" : ", (";
    first = false;
    ring(p.outer);
    for (const auto& h : p.holes) {
      out += ", ";
      ring(h);
    }
    out += ")";
  }
  return out + ")";
}

}  // namespace cspace
