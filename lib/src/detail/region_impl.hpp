// SPDX-License-Identifier: MIT
// Private: what a Region holds, and the exact helpers the C-space modules share.
#pragma once

#include <cspace/region.hpp>

#include "detail/cgal.hpp"

#include <vector>

namespace cspace {

/// Polygons with holes, outer boundaries counter-clockwise and holes clockwise, with pairwise
/// disjoint interiors.
struct Region::Impl {
  std::vector<detail::CPolygonWithHoles> polygons;
  bool convex = false;  // exactly one convex polygon without holes
};

namespace detail {

/// A Region of polygons that already satisfy Region::Impl's invariants.
Region make_region(std::vector<CPolygonWithHoles> polygons);
/// The same polygon with the outer boundary counter-clockwise and holes clockwise.
CPolygonWithHoles oriented(CPolygonWithHoles polygon);
/// A counter-clockwise copy.
CPolygon counterclockwise(CPolygon polygon);

}  // namespace detail
}  // namespace cspace
