// SPDX-License-Identifier: MIT
#include <cspace/error.hpp>
#include <cspace/minkowski.hpp>
#include <cspace/region.hpp>
#include <cspace/scene_io.hpp>

#include "random_polygons.hpp"

#include <gtest/gtest.h>

namespace cspace {
namespace {

ExactPoint2 pt(const char* x, const char* y) { return {Decimal::parse(x), Decimal::parse(y)}; }
Region box(const char* x0, const char* y0, const char* x1, const char* y1) {
  return Region::box({pt(x0, y0), pt(x1, y1)});
}

TEST(Region, BooleanOperationsAreExact) {
  const Region a = box("0", "0", "2", "2");
  const Region b = box("1", "1", "3", "3");
  EXPECT_DOUBLE_EQ(a.united(b).area(), 7.0);
  EXPECT_DOUBLE_EQ(a.intersected(b).area(), 1.0);
  EXPECT_DOUBLE_EQ(a.subtracted(b).area(), 3.0);
  EXPECT_EQ(a.united(b).components(), 1u);
  EXPECT_TRUE(Region().empty());
  EXPECT_DOUBLE_EQ(Region::union_of({a, b, box("10", "10", "11", "11")}).area(), 8.0);
  EXPECT_EQ(Region::union_of({a, b, box("10", "10", "11", "11")}).components(), 2u);
  // A hole punched by subtraction.
  const Region ring = box("0", "0", "4", "4").subtracted(box("1", "1", "3", "3"));
  ASSERT_EQ(ring.polygons().size(), 1u);
  EXPECT_EQ(ring.polygons()[0].holes.size(), 1u);
  EXPECT_FALSE(ring.is_convex());
  EXPECT_TRUE(a.is_convex());
  EXPECT_EQ(to_wkt(Region()), "POLYGON EMPTY");
  EXPECT_EQ(to_wkt(box("0", "0", "1", "0.5")), "MULTIPOLYGON (((0 0, 1 0, 1 0.5, 0 0.5, 0 0)))");
  EXPECT_THROW(box("0", "0", "0", "1"), InvalidArgument);
  // The WKT reads back (as doubles printed with 17 digits) to the same shapes.
  const Scene back = parse_wkt(to_wkt(ring.united(box("5", "5", "6", "6"))));
  ASSERT_EQ(back.obstacles.size(), 2u);
  EXPECT_EQ(back.obstacles[0].shape.holes.size() + back.obstacles[1].shape.holes.size(), 1u);
}

TEST(Region, ContactIsExactForDecimalText) {
  // Exactly touching at x = 0.3 = 0.1 + 0.2.
  const Region left = box("0", "0", "0.1", "1");
  const Region right = box("0.3", "0", "1", "1");
  const Region gap = Region(make_rectangle(Decimal::parse("0.1"), Decimal(0), Decimal::parse("0.2"), Decimal(1)));
  EXPECT_EQ(relate(left, right).contact, Contact::disjoint);
  EXPECT_EQ(relate(gap, right).contact, Contact::touching);
  EXPECT_EQ(relate(gap, left).contact, Contact::touching);
  EXPECT_EQ(relate(box("0", "0", "1", "1"), box("1", "1", "2", "2")).contact, Contact::touching);  // a corner
  const Relation r = relate(box("0", "0", "1", "1"), box("0.5", "0.5", "2", "2"));
  EXPECT_EQ(r.contact, Contact::overlapping);
  EXPECT_DOUBLE_EQ(r.overlap_area, 0.25);
  // Inside a hole: disjoint; on the hole's edge: touching.
  const Region ring = box("0", "0", "4", "4").subtracted(box("1", "1", "3", "3"));
  EXPECT_EQ(relate(ring, box("1.5", "1.5", "2.5", "2.5")).contact, Contact::disjoint);
  EXPECT_EQ(relate(ring, box("1", "1.5", "2.5", "2.5")).contact, Contact::touching);
  EXPECT_EQ(relate(ring, box("0.5", "1.5", "2.5", "2.5")).contact, Contact::overlapping);
}

TEST(Region, ConvexFastPathAgreesWithTheGeneralPath) {
  // The separating-edge test for convex pairs against CGAL's regularised intersection plus
  // boundary test, reached by adding a far-away square so the region is no longer convex.
  std::mt19937_64 rng(11);
  const Region far = box("1000", "1000", "1001", "1001");
  int seen[3] = {0, 0, 0};
  const Decimal half = Decimal::parse("0.5");
  for (int trial = 0; trial < 400; ++trial) {
    const Polygon a = test::random_convex(rng, 0, 0, 3 + trial % 6, 1.0);
    Polygon b;
    if (trial % 4 < 2) {
      // Point reflection through a vertex (touching there) or an edge midpoint (touching
      // along the edge): b = 2c - a.
      const ExactPoint2& v0 = a.vertices[0];
      const ExactPoint2& v1 = a.vertices[1];
      const ExactPoint2 c = trial % 4 == 0 ? v0 : ExactPoint2{(v0.x + v1.x) * half, (v0.y + v1.y) * half};
      for (const auto& v : a.vertices) b.vertices.push_back({c.x + c.x - v.x, c.y + c.y - v.y});
    } else {
      std::uniform_real_distribution<double> offset(-2.2, 2.2);
      b = test::random_convex(rng, 0, 0, 3 + trial % 4, 1.0);
      const Decimal dx = test::decimal(offset(rng)), dy = test::decimal(offset(rng));
      for (auto& v : b.vertices) v = {v.x + dx, v.y + dy};
    }
    const Region ra(a), rb(b);
    ASSERT_TRUE(ra.is_convex() && rb.is_convex());
    const Relation fast = relate(ra, rb);
    const Relation general = relate(ra.united(far), rb);
    EXPECT_EQ(fast.contact, general.contact) << trial;
    EXPECT_NEAR(fast.overlap_area, general.overlap_area, 1e-12) << trial;
    ++seen[static_cast<int>(fast.contact)];
  }
  EXPECT_GT(seen[0], 20);
  EXPECT_GE(seen[1], 200);
  EXPECT_GT(seen[2], 20);
}

}  // namespace
}  // namespace cspace
