// SPDX-License-Identifier: MIT
// The boundary module on its own: nodes, wedges and point location against CGAL's own point
// location of the region's polygons.
#include "boundary/boundary.hpp"
#include "detail/region_impl.hpp"

#include <cspace/region.hpp>

#include <gtest/gtest.h>

#include <random>

namespace cspace::detail {
namespace {

Polygon rect(int x, int y, int w, int h) { return make_rectangle(Decimal(x), Decimal(y), Decimal(w), Decimal(h)); }

// The free region of a 10 x 10 box with two square obstacles meeting at the corner (5, 5).
Region pinched() {
  return Region(rect(0, 0, 10, 10)).subtracted(Region(rect(3, 3, 2, 2)).united(Region(rect(5, 5, 2, 2))));
}

TEST(Boundary, NodesWedgesAndRings) {
  const Region free = pinched();
  const Boundary b(free);
  ASSERT_GE(b.rings().size(), 2u);  // the box, and the holes (CGAL may split them at the pinch)
  EXPECT_EQ(b.nodes().size(), 4u + 7u);  // the pinch point is one node
  const int pinch = b.find_node(CPoint(5, 5));
  ASSERT_GE(pinch, 0);
  EXPECT_EQ(b.node(pinch).wedges.size(), 2u);
  EXPECT_EQ(b.find_node(CPoint(6, 5)), -1);
  // Every edge runs between consecutive ring nodes, the free region on its left: the point
  // just left of its midpoint is free, the point just right is not.
  for (const BoundaryEdge& e : b.edges()) {
    const CPoint a = b.node(e.a).exact, c = b.node(e.b).exact;
    const CPoint mid = CGAL::midpoint(a, c);
    const auto normal = (c - a).perpendicular(CGAL::COUNTERCLOCKWISE) / 1000;
    EXPECT_TRUE(b.locate(mid + normal).free());
    EXPECT_FALSE(b.locate(mid - normal).free());
    EXPECT_EQ(b.locate(mid).kind, Location::Kind::edge);
  }
}

TEST(Boundary, LocateAgreesWithCgalOnRandomPoints) {
  // A box with a hole holding an island: parity through nested rings.
  const Region free = Region(rect(0, 0, 20, 20))
                          .subtracted(Region(PolygonWithHoles{rect(4, 4, 12, 12), {rect(7, 7, 6, 6)}}))
                          .united(Region(rect(9, 9, 2, 2)));
  const Boundary b(free);
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> coordinate(-8, 168);  // eighths, so many points land on edges and vertices
  int counts[4] = {0, 0, 0, 0};
  std::vector<CPoint> points;
  for (const BoundaryNode& v : b.nodes()) points.push_back(v.exact);  // every vertex, too
  for (int i = 0; i < 4000; ++i) points.emplace_back(FT(coordinate(rng)) / 8, FT(coordinate(rng)) / 8);
  for (const CPoint& p : points) {
    bool inside = false, on_boundary = false;
    for (const auto& poly : free.impl().polygons) {
      const CGAL::Bounded_side outer = poly.outer_boundary().bounded_side(p);
      if (outer == CGAL::ON_BOUNDARY) on_boundary = true;
      bool in = outer == CGAL::ON_BOUNDED_SIDE;
      for (auto h = poly.holes_begin(); h != poly.holes_end(); ++h) {
        const CGAL::Bounded_side side = h->bounded_side(p);
        if (side == CGAL::ON_BOUNDARY) on_boundary = true;
        if (side != CGAL::ON_UNBOUNDED_SIDE) in = false;
      }
      inside = inside || in;
    }
    const Location where = b.locate(p);
    ++counts[static_cast<int>(where.kind)];
    if (on_boundary) {
      EXPECT_TRUE(where.kind == Location::Kind::vertex || where.kind == Location::Kind::edge) << p;
    } else {
      EXPECT_EQ(where.kind, inside ? Location::Kind::interior : Location::Kind::exterior) << p;
    }
  }
  for (int k = 0; k < 4; ++k) EXPECT_GT(counts[k], 10) << k;  // every kind of answer was exercised
}

}  // namespace
}  // namespace cspace::detail
