// SPDX-License-Identifier: MIT
// Polygon value functions that need no CGAL.
#include <cspace/error.hpp>
#include <cspace/polygon.hpp>

#include <algorithm>
#include <cmath>

namespace cspace {

Decimal twice_signed_area(const Polygon& polygon) {
  const auto& v = polygon.vertices;
  Decimal sum;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const ExactPoint2& a = v[i];
    const ExactPoint2& b = v[(i + 1) % n];
    sum = sum + (a.x * b.y - b.x * a.y);
  }
  return sum;
}

double area(const Polygon& polygon) {
  // Double shoelace relative to the first vertex: accurate enough for reporting, and cheap.
  const auto p = to_points(polygon);
  double sum = 0.0;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Point2 a = p[i] - p[0];
    const Point2 b = p[i + 1] - p[0];
    sum += a.x() * b.y() - a.y() * b.x();
  }
  return std::fabs(sum) / 2.0;
}

bool is_counterclockwise(const Polygon& polygon) { return twice_signed_area(polygon).sign() > 0; }

Polygon reversed(const Polygon& polygon) {
  Polygon r = polygon;
  if (r.vertices.size() > 1) std::reverse(r.vertices.begin() + 1, r.vertices.end());
  return r;
}

std::vector<Point2> to_points(const Polygon& polygon) {
  std::vector<Point2> points;
  points.reserve(polygon.vertices.size());
  for (const ExactPoint2& v : polygon.vertices) points.push_back(v.approx());
  return points;
}

ExactBox2 bounding_box(const Polygon& polygon) {
  if (polygon.vertices.empty()) throw InvalidArgument("bounding box of a polygon without vertices");
  ExactBox2 box{polygon.vertices.front(), polygon.vertices.front()};
  for (const ExactPoint2& v : polygon.vertices) {
    if (v.x < box.min.x) box.min.x = v.x;
    if (v.y < box.min.y) box.min.y = v.y;
    if (v.x > box.max.x) box.max.x = v.x;
    if (v.y > box.max.y) box.max.y = v.y;
  }
  return box;
}

Polygon make_rectangle(const Decimal& x, const Decimal& y, const Decimal& w, const Decimal& h) {
  if (w.sign() <= 0) throw InvalidArgument("rectangle width must be positive, got " + w.to_string());
  if (h.sign() <= 0) {
    throw InvalidArgument("rectangle height must be positive, got " + h.to_string());
  }
  const Decimal x1 = x + w;
  const Decimal y1 = y + h;
  return Polygon{{{x, y}, {x1, y}, {x1, y1}, {x, y1}}};
}

std::optional<std::array<Decimal, 4>> as_rectangle(const Polygon& polygon) {
  const auto& v = polygon.vertices;
  if (v.size() != 4) return std::nullopt;
  const Decimal w = v[1].x - v[0].x;
  const Decimal h = v[2].y - v[1].y;
  if (w.sign() <= 0 || h.sign() <= 0) return std::nullopt;
  if (make_rectangle(v[0].x, v[0].y, w, h) != polygon) return std::nullopt;
  return std::array<Decimal, 4>{v[0].x, v[0].y, w, h};
}

}  // namespace cspace
