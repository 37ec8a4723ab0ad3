// SPDX-License-Identifier: MIT
// Private: the exact CGAL kernel and conversions from cspace's exact layer. Only .cpp files
// that do exact geometry include this (CGAL headers are slow to compile).
#pragma once

#include <cspace/exact.hpp>
#include <cspace/polygon.hpp>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <vector>

namespace cspace::detail {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = Kernel::FT;
using CPoint = Kernel::Point_2;
using CSegment = Kernel::Segment_2;
using CPolygon = CGAL::Polygon_2<Kernel>;
using CPolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;

/// The exact rational value of a decimal, without rounding.
FT to_ft(const Decimal& d);
/// The exact point.
inline CPoint to_cgal(const ExactPoint2& p) { return {to_ft(p.x), to_ft(p.y)}; }
/// The exact polygon, vertices in the same order.
CPolygon to_cgal(const Polygon& polygon);
/// The exact polygon with holes, rings in the same order and orientation.
CPolygonWithHoles to_cgal(const PolygonWithHoles& polygon);
/// Where q lies relative to the closed region of a polygon with holes (any ring orientation):
/// ON_BOUNDED_SIDE inside, ON_BOUNDARY on a ring, ON_UNBOUNDED_SIDE outside or in a hole. The
/// one exact point-in-polygon test the library's modules share.
CGAL::Bounded_side bounded_side(const CPolygonWithHoles& polygon, const CPoint& q);
/// The double nearest to an exact number (CGAL::to_double gives an approximation that can be
/// an ulp off, printing 3.000000000000001 for 3): the interval when it is a single double, else
/// the exact value rounded to nearest.
double nearest_double(const FT& x);
/// The nearest double point of an exact point, coordinate by coordinate.
inline Point2 to_point2(const CPoint& p) { return {nearest_double(p.x()), nearest_double(p.y())}; }

}  // namespace cspace::detail
