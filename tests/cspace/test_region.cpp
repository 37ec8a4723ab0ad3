// SPDX-License-Identifier: MIT
#include <cspace/error.hpp>
#include <cspace/minkowski.hpp>
#include <cspace/region.hpp>
#include <cspace/scene_io.hpp>

#include "random_polygons.hpp"

#include <gtest/gtest.h>

#include <algorithm>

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

// Do the closed segments pq and rs meet? Exact, by orientations in decimal arithmetic.
int orientation(const ExactPoint2& a, const ExactPoint2& b, const ExactPoint2& c) {
  return ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)).sign();
}
bool on_segment(const ExactPoint2& p, const ExactPoint2& q, const ExactPoint2& r) {
  return orientation(p, q, r) == 0 && std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) &&
         std::min(p.y, q.y) <= r.y && r.y <= std::max(p.y, q.y);
}
bool segments_meet(const ExactPoint2& p, const ExactPoint2& q, const ExactPoint2& r, const ExactPoint2& s) {
  const int o1 = orientation(p, q, r), o2 = orientation(p, q, s), o3 = orientation(r, s, p), o4 = orientation(r, s, q);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return on_segment(p, q, r) || on_segment(p, q, s) || on_segment(r, s, p) || on_segment(r, s, q);
}
std::vector<std::pair<ExactPoint2, ExactPoint2>> edges_of(const PolygonWithHoles& shape) {
  std::vector<std::pair<ExactPoint2, ExactPoint2>> out;
  auto add = [&](const Polygon& ring) {
    for (std::size_t i = 0; i < ring.vertices.size(); ++i) {
      out.emplace_back(ring.vertices[i], ring.vertices[(i + 1) % ring.vertices.size()]);
    }
  };
  add(shape.outer);
  for (const Polygon& h : shape.holes) add(h);
  return out;
}

TEST(Region, ClippingPathAgreesWithBooleanIntersection) {
  // relate() clips the non-convex side by the convex one; the oracle is the Boolean
  // intersection for the area and an all-pairs exact segment test for touching. Coordinates on
  // a 0.1 lattice and axis-aligned boxes on a 0.5 lattice make shared edges and vertices common;
  // the non-convex side sometimes has a hole.
  std::mt19937_64 rng(77);
  int seen[3] = {0, 0, 0};
  for (int trial = 0; trial < 300; ++trial) {
    Polygon star = test::random_star(rng, 0, 0, 5 + trial % 5, 0.6, 2.0);
    for (ExactPoint2& v : star.vertices) v = {test::decimal(v.x.to_double(), 1), test::decimal(v.y.to_double(), 1)};
    if (find_defect(star)) continue;
    PolygonWithHoles other{star, {}};
    if (trial % 3 == 0) {
      other = {make_rectangle(Decimal(-3), Decimal(-3), Decimal(6), Decimal(6)), {star}};
    }
    std::uniform_int_distribution<int> half_units(-6, 4);
    const Decimal half = Decimal::parse("0.5");
    Decimal x = Decimal(half_units(rng)) * half, y = Decimal(half_units(rng)) * half;
    const Decimal w = Decimal(1 + trial % 3) * half, h = Decimal(1 + trial % 4) * half;
    if (trial % 3 != 0 && trial % 2 == 1) {
      // Against the star's rightmost vertex from the right: touching there.
      const ExactPoint2 right = *std::max_element(star.vertices.begin(), star.vertices.end(),
                                                  [](const ExactPoint2& a, const ExactPoint2& b) { return a.x < b.x; });
      x = right.x;
      y = right.y - h * half;
    }
    const Polygon rect = make_rectangle(x, y, w, h);
    const Region convex(rect), shape(other);
    ASSERT_TRUE(convex.is_convex());
    if (shape.is_convex()) continue;  // a star that came out convex: not this path
    const Region common = shape.intersected(convex);
    bool boundaries = false;
    for (const auto& [p, q] : edges_of(other)) {
      for (const auto& [r, s2] : edges_of({rect, {}})) boundaries = boundaries || segments_meet(p, q, r, s2);
    }
    const Contact expected = !common.empty() ? Contact::overlapping : (boundaries ? Contact::touching : Contact::disjoint);
    for (const Relation& r : {relate(convex, shape), relate(shape, convex)}) {
      Scene shown;
      shown.obstacles = {{"rect", {rect, {}}}, {"other", other}};
      EXPECT_EQ(r.contact, expected) << trial << "\n" << format_scene(shown);
      EXPECT_NEAR(r.overlap_area, common.empty() ? 0.0 : common.area(), 1e-12) << trial;
    }
    ++seen[static_cast<int>(expected)];
  }
  EXPECT_GT(seen[0], 20);
  EXPECT_GT(seen[1], 20);
  EXPECT_GT(seen[2], 20);
}

}  // namespace
}  // namespace cspace
