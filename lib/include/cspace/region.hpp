// SPDX-License-Identifier: MIT
// Exact closed polygonal regions (results of Minkowski sums and Boolean operations).
#pragma once

#include <cspace/export.hpp>
#include <cspace/polygon.hpp>

#include <memory>
#include <string>
#include <vector>

namespace cspace {

/// A polygon with holes in doubles, for drawing and output.
struct ApproxPolygon {
  std::vector<Point2> outer;               ///< outer boundary, counter-clockwise
  std::vector<std::vector<Point2>> holes;  ///< holes, clockwise
};

/// A closed region of the plane bounded by line segments, held exactly: its vertices are
/// rational numbers (sums and intersections of the exact input coordinates, exact rotations),
/// so Boolean operations and contact tests on it are decided without rounding. It is a set of
/// polygons with holes with pairwise disjoint interiors, possibly empty. Copies share the same
/// immutable data and are cheap. Implementation: CGAL Epeck polygons with holes.
class CSPACE_EXPORT Region {
 public:
  /// The empty region.
  Region();
  /// The region of a valid polygon with holes (InvalidArgument when find_defect() reports one).
  explicit Region(const PolygonWithHoles& polygon);
  /// The region of a valid simple polygon.
  explicit Region(const Polygon& polygon);
  /// The axis-aligned box [min, max] (InvalidArgument unless min < max in both axes).
  static Region box(const ExactBox2& box);

  /// True when the region has no points.
  bool empty() const;
  /// The area, computed exactly and rounded once.
  double area() const;
  /// Number of connected polygons with holes.
  std::size_t components() const;
  /// Total number of boundary vertices.
  std::size_t vertex_count() const;
  /// True when the region is one convex polygon without holes.
  bool is_convex() const;
  /// A bounding box that contains the region (rounded outward); an inverted box when empty.
  Box2 bounding_box() const;
  /// The polygons with their vertices rounded to doubles: outer boundaries counter-clockwise,
  /// holes clockwise.
  std::vector<ApproxPolygon> polygons() const;

  /// Regularised union (the closure of the union of the interiors).
  Region united(const Region& other) const;
  /// Regularised intersection: lower-dimensional contact (shared edges, touching vertices)
  /// is dropped, so touching regions intersect in the empty region.
  Region intersected(const Region& other) const;
  /// Regularised difference.
  Region subtracted(const Region& other) const;
  /// Regularised union of many regions (divide and conquer; faster than folding united()).
  static Region union_of(const std::vector<Region>& regions);

  struct Impl;  ///< private: CGAL data (lib/src/detail/region_impl.hpp)
  /// Private: the CGAL data, for cspace's own modules.
  const Impl& impl() const { return *impl_; }
  /// Private: wraps CGAL data.
  explicit Region(std::shared_ptr<const Impl> impl);

 private:
  std::shared_ptr<const Impl> impl_;
};

/// How two closed regions meet, decided exactly.
enum class Contact {
  disjoint,     ///< no common point
  touching,     ///< common boundary points only: interiors disjoint
  overlapping,  ///< interiors meet (the intersection has positive area)
};

/// "disjoint", "touching" or "overlapping".
CSPACE_EXPORT const char* to_string(Contact contact);

/// The contact of two regions and the area they share.
struct Relation {
  Contact contact = Contact::disjoint;  ///< exact classification
  double overlap_area = 0.0;            ///< area of the intersection (exact, rounded once)
};

/// Classifies how `a` and `b` meet. Convex pairs use exact separating-edge tests; others use
/// CGAL's regularised intersection plus an exact test of boundary segments.
CSPACE_EXPORT Relation relate(const Region& a, const Region& b);

/// The region as WKT (`MULTIPOLYGON`, or `POLYGON EMPTY`), vertices rounded to doubles printed
/// with 17 significant digits.
CSPACE_EXPORT std::string to_wkt(const Region& region);

}  // namespace cspace
