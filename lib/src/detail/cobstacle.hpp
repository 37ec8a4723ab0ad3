// SPDX-License-Identifier: MIT
// Private: exact pieces of C-obstacle construction shared by minkowski.cpp, free_space.cpp
// and overlap.cpp.
#pragma once

#include <cspace/minkowski.hpp>

#include "detail/region_impl.hpp"

#include <array>
#include <optional>

namespace cspace::detail {

/// An exact rotation: sin² + cos² = 1 exactly.
struct RationalRotation {
  FT sin = 0;
  FT cos = 1;
  ExactRotation info;
};

/// The rotation cspace uses for a heading (see ExactRotation).
RationalRotation rational_rotation(double theta_degrees);
/// −R(θ)·robot as a counter-clockwise exact polygon (empty for a point robot).
CPolygon reflected_robot(const Polygon& robot, const RationalRotation& rotation);
/// A ⊕ reflected robot; the obstacle itself for a point robot. `obstacle` must be oriented.
Region cobstacle_exact(const CPolygonWithHoles& obstacle, const CPolygon& reflected_robot);
/// Convex pieces covering an oriented polygon with holes (itself when convex, else a
/// constrained triangulation), counter-clockwise.
std::vector<CPolygon> convex_pieces(const CPolygonWithHoles& polygon);
/// A robot's C-space at one heading: the rotation (computed once), each obstacle's C-obstacle
/// (computed once, in scene order) and the free space they leave.
struct CSpace {
  RationalRotation rotation;
  std::vector<Region> blocked;
  Region free;
  /// Where the robot stays inside the bounds: the closed box [x0, x1] × [y0, y1] of reference
  /// points (x0 > x1 or y0 > y1 when the robot is wider than the bounds), when there are bounds.
  std::optional<std::array<FT, 4>> bounds_box;
  /// Where it stays inside the enclosures (regularised), when there are enclosures.
  std::optional<Region> enclosed;
  /// Is p inside the closed workspace of the reference point (the box and the enclosures)?
  bool in_workspace(const CPoint& p) const;
};
/// The C-space of `robot` (no vertices: a point) at `theta_degrees` in a scene with bounds or
/// enclosures (InvalidArgument otherwise, or for an invalid robot). With `blocked` false, a
/// point's `blocked` may be left empty (when the free space is found without them).
CSpace build_cspace(const Scene& scene, const Polygon& robot, double theta_degrees, bool blocked = true);
/// `workspace` minus the union of `blocked`, when the workspace is one axis-aligned rectangle
/// and every polygon of `blocked` is one too: the boundary by two sweeps over the rectangles'
/// distinct coordinates, O((n + b) log n) for b boundary pieces, in the form CGAL's Boolean
/// operations give (without the straight vertices CGAL keeps where rectangles meet along a
/// line). Nothing when the input does not qualify.
std::optional<Region> box_minus_rectangles(const Region& workspace, const std::vector<Region>& blocked);
/// The same for a point in a scene whose workspace (bounds and at most one enclosure) is a
/// rectangle and whose obstacles are rectangles, read from the decimals: no exact polygon is
/// built for the obstacles, only exact numbers for their distinct coordinates.
std::optional<Region> box_minus_rectangles(const Scene& scene);
/// The sum of two oriented polygons with holes by the given method.
Region minkowski_sum_exact(const CPolygonWithHoles& a, const CPolygonWithHoles& b,
                           MinkowskiMethod method);

}  // namespace cspace::detail
