// SPDX-License-Identifier: MIT
// Polygons with exact decimal vertices, and the plain geometric value types around them.
#pragma once

#include <cspace/exact.hpp>
#include <cspace/export.hpp>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cspace {

/// An axis-aligned box in world units (doubles), e.g. a drawing extent.
struct Box2 {
  Point2 min{0.0, 0.0};  ///< lower-left corner
  Point2 max{0.0, 0.0};  ///< upper-right corner
};

/// An axis-aligned box with exact corners; valid when min.x < max.x and min.y < max.y.
struct ExactBox2 {
  ExactPoint2 min;  ///< lower-left corner
  ExactPoint2 max;  ///< upper-right corner
  friend bool operator==(const ExactBox2& a, const ExactBox2& b) noexcept {
    return a.min == b.min && a.max == b.max;
  }
  friend bool operator!=(const ExactBox2& a, const ExactBox2& b) noexcept { return !(a == b); }
};

/// A rigid placement in the plane: position in world units, heading `theta` in radians,
/// counter-clockwise from the +x axis.
struct Pose2 {
  Point2 position{0.0, 0.0};  ///< world position of the body frame's origin
  double theta = 0.0;         ///< heading, radians, counter-clockwise
};

/// A simple polygon given by its vertices in order, either orientation, without repeating the
/// first vertex at the end. Valid (see find_defect) when it has at least 3 vertices, no two
/// consecutive vertices are equal, its area is not zero and no two edges meet except
/// consecutive edges at their shared vertex.
struct Polygon {
  std::vector<ExactPoint2> vertices;  ///< boundary, in order
  friend bool operator==(const Polygon& a, const Polygon& b) { return a.vertices == b.vertices; }
  friend bool operator!=(const Polygon& a, const Polygon& b) { return !(a == b); }
};

/// A polygon with holes: a simple outer boundary and simple holes strictly inside it whose
/// interiors are pairwise disjoint. The orientation of each ring is free.
struct PolygonWithHoles {
  Polygon outer;               ///< outer boundary
  std::vector<Polygon> holes;  ///< holes, each inside `outer`
  friend bool operator==(const PolygonWithHoles& a, const PolygonWithHoles& b) {
    return a.outer == b.outer && a.holes == b.holes;
  }
  friend bool operator!=(const PolygonWithHoles& a, const PolygonWithHoles& b) {
    return !(a == b);
  }
};

/// What is wrong with a polygon, and where.
struct PolygonDefect {
  /// The kinds of defect find_defect() reports.
  enum class Kind {
    too_few_vertices,   ///< fewer than 3 distinct vertices
    repeated_vertex,    ///< two consecutive vertices are equal
    zero_area,          ///< all vertices on one line
    self_intersection,  ///< two edges meet other than consecutive ones at their shared vertex
    hole_outside,       ///< a hole is not strictly inside the outer boundary
    holes_overlap,      ///< two holes share interior points or boundary points
    out_of_range,       ///< a coordinate beyond ±1e100 (see within_coordinate_range())
  };
  Kind kind;            ///< what is wrong
  std::size_t vertex;   ///< 0-based index of the first vertex involved
  std::size_t ring;     ///< 0 for the outer boundary (or a plain polygon), 1 + i for hole i
  std::string message;  ///< e.g. "edge 2 (vertices 2-3) crosses edge 5 (vertices 5-6)"
};

/// The exact value of twice the signed area (shoelace formula); positive for
/// counter-clockwise vertex order.
CSPACE_EXPORT Decimal twice_signed_area(const Polygon& polygon);
/// Area as a double (absolute value).
CSPACE_EXPORT double area(const Polygon& polygon);
/// True when the vertices run counter-clockwise (exact, from twice_signed_area).
CSPACE_EXPORT bool is_counterclockwise(const Polygon& polygon);
/// The same polygon with its vertex order reversed (first vertex kept first).
CSPACE_EXPORT Polygon reversed(const Polygon& polygon);
/// The vertices as doubles.
CSPACE_EXPORT std::vector<Point2> to_points(const Polygon& polygon);
/// The exact bounding box; InvalidArgument for a polygon without vertices.
CSPACE_EXPORT ExactBox2 bounding_box(const Polygon& polygon);
/// The axis-aligned rectangle `Rectangle{x, y, w, h}` with lower-left corner (x, y), as a
/// counter-clockwise polygon starting at (x, y); InvalidArgument unless w > 0 and h > 0.
CSPACE_EXPORT Polygon make_rectangle(const Decimal& x, const Decimal& y, const Decimal& w,
                                     const Decimal& h);
/// If `polygon` is exactly what make_rectangle() builds, its {x, y, w, h}.
CSPACE_EXPORT std::optional<std::array<Decimal, 4>> as_rectangle(const Polygon& polygon);

/// Where a point lies relative to a closed polygonal region.
enum class PointSide {
  outside,   ///< not in the region (for a polygon with holes: outside it, or inside a hole)
  boundary,  ///< on a ring
  inside,    ///< in the interior
};

/// Where `p` lies relative to the closed polygon (either orientation), exactly. O(n).
CSPACE_EXPORT PointSide locate_point(const Polygon& polygon, const ExactPoint2& p);
/// Where `p` lies relative to the closed polygon with holes (on a hole's ring is `boundary`).
CSPACE_EXPORT PointSide locate_point(const PolygonWithHoles& polygon, const ExactPoint2& p);

/// The first defect of a polygon, decided exactly, or nothing when it is valid. O(n log n)
/// (CGAL's sweep-line simplicity test); locating the crossing edges of a non-simple polygon
/// costs O(n²) and is only done when there is one.
CSPACE_EXPORT std::optional<PolygonDefect> find_defect(const Polygon& polygon);
/// The first defect of a polygon with holes: each ring as above, then every hole strictly
/// inside the outer ring and holes pairwise disjoint.
CSPACE_EXPORT std::optional<PolygonDefect> find_defect(const PolygonWithHoles& polygon);
/// Throws InvalidArgument "polygon 'NAME': MESSAGE" when find_defect() reports a defect.
CSPACE_EXPORT void validate(const PolygonWithHoles& polygon, std::string_view name);

}  // namespace cspace
