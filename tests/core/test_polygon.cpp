// SPDX-License-Identifier: MIT
#include <cspace/error.hpp>
#include <cspace/polygon.hpp>

#include <gtest/gtest.h>

namespace cspace {
namespace {

Polygon poly(std::initializer_list<std::pair<const char*, const char*>> xy) {
  Polygon p;
  for (const auto& [x, y] : xy) p.vertices.push_back({Decimal::parse(x), Decimal::parse(y)});
  return p;
}

using Kind = PolygonDefect::Kind;

std::optional<Kind> kind_of(const Polygon& p) {
  const auto d = find_defect(p);
  return d ? std::optional<Kind>(d->kind) : std::nullopt;
}

TEST(Polygon, AreaAndOrientationAreExact) {
  const Polygon square = poly({{"0", "0"}, {"0.1", "0"}, {"0.1", "0.1"}, {"0", "0.1"}});
  EXPECT_EQ(twice_signed_area(square), Decimal::parse("0.02"));
  EXPECT_TRUE(is_counterclockwise(square));
  EXPECT_FALSE(is_counterclockwise(reversed(square)));
  EXPECT_EQ(twice_signed_area(reversed(square)), -Decimal::parse("0.02"));
  EXPECT_NEAR(area(square), 0.01, 1e-15);
  EXPECT_EQ(reversed(square).vertices.front(), square.vertices.front());
}

TEST(Polygon, RectangleHelpersAgree) {
  const Polygon r = make_rectangle(Decimal(3), Decimal(3), Decimal(1), Decimal(4));
  EXPECT_EQ(r, poly({{"3", "3"}, {"4", "3"}, {"4", "7"}, {"3", "7"}}));
  const auto back = as_rectangle(r);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ((*back)[3], Decimal(4));
  EXPECT_FALSE(as_rectangle(reversed(r)).has_value());
  EXPECT_THROW(make_rectangle(Decimal(0), Decimal(0), Decimal(0), Decimal(1)), InvalidArgument);
  EXPECT_THROW(make_rectangle(Decimal(0), Decimal(0), Decimal(1), Decimal(-1)), InvalidArgument);
  const ExactBox2 box = bounding_box(r);
  EXPECT_EQ(box.min, (ExactPoint2{Decimal(3), Decimal(3)}));
  EXPECT_EQ(box.max, (ExactPoint2{Decimal(4), Decimal(7)}));
}

TEST(Polygon, ValidPolygonsHaveNoDefect) {
  EXPECT_FALSE(kind_of(poly({{"0", "0"}, {"1", "0"}, {"0", "1"}})));
  // A collinear vertex inside an edge is allowed.
  EXPECT_FALSE(kind_of(poly({{"0", "0"}, {"1", "0"}, {"2", "0"}, {"2", "2"}})));
  // Non-convex, clockwise.
  EXPECT_FALSE(kind_of(poly({{"0", "0"}, {"0", "2"}, {"1", "1"}, {"2", "2"}, {"2", "0"}})));
}

TEST(Polygon, DefectsAreFoundAndNamed) {
  EXPECT_EQ(kind_of(poly({{"0", "0"}, {"1", "0"}})), Kind::too_few_vertices);
  EXPECT_EQ(kind_of(poly({{"0", "0"}, {"1", "0"}, {"0", "0"}, {"1", "0"}})), Kind::too_few_vertices);
  EXPECT_EQ(kind_of(poly({{"0", "0"}, {"1", "0"}, {"1", "0"}, {"1", "1"}})), Kind::repeated_vertex);
  EXPECT_EQ(kind_of(poly({{"0", "0"}, {"1", "1"}, {"2", "2"}})), Kind::zero_area);
  // 1e100 is the largest coordinate magnitude; 1e308 would overflow squared distances.
  EXPECT_FALSE(find_defect(poly({{"0", "0"}, {"1e100", "0"}, {"0", "-1e100"}})));
  const auto far = find_defect(poly({{"0", "0"}, {"1", "0"}, {"0", "1e308"}}));
  ASSERT_TRUE(far);
  EXPECT_EQ(far->kind, Kind::out_of_range);
  EXPECT_EQ(far->vertex, 2u);
  EXPECT_EQ(far->message, "vertex 3 has a coordinate beyond ±1e100");
  const Polygon bowtie = poly({{"0", "0"}, {"2", "2"}, {"2", "0"}, {"0", "2"}});
  const auto d = find_defect(bowtie);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->kind, Kind::self_intersection);
  EXPECT_EQ(d->message, "is not simple: edge 1 (vertices 1-2) meets edge 3 (vertices 3-4)");
  // An edge folding back along its predecessor is not simple either.
  EXPECT_EQ(kind_of(poly({{"0", "0"}, {"2", "0"}, {"1", "0"}, {"1", "1"}})), Kind::self_intersection);
  // Two vertices touching (a pinched polygon) is not simple.
  EXPECT_EQ(kind_of(poly({{"0", "0"}, {"2", "0"}, {"1", "1"}, {"2", "2"}, {"0", "2"}, {"1", "1"}})),
            Kind::self_intersection);
}

TEST(Polygon, HolesMustBeInsideAndDisjoint) {
  const Polygon outer = poly({{"0", "0"}, {"10", "0"}, {"10", "10"}, {"0", "10"}});
  const Polygon h1 = poly({{"1", "1"}, {"2", "1"}, {"2", "2"}, {"1", "2"}});
  const Polygon h2 = poly({{"5", "5"}, {"6", "5"}, {"6", "6"}, {"5", "6"}});
  EXPECT_FALSE(find_defect(PolygonWithHoles{outer, {h1, h2}}));
  const Polygon touching = poly({{"0", "1"}, {"2", "1"}, {"2", "2"}});
  EXPECT_EQ(find_defect(PolygonWithHoles{outer, {touching}})->kind, Kind::hole_outside);
  const Polygon outside = poly({{"11", "1"}, {"12", "1"}, {"12", "2"}});
  EXPECT_EQ(find_defect(PolygonWithHoles{outer, {outside}})->kind, Kind::hole_outside);
  const Polygon inside_h1 = poly({{"1.2", "1.2"}, {"1.8", "1.2"}, {"1.8", "1.8"}});
  EXPECT_EQ(find_defect(PolygonWithHoles{outer, {h1, inside_h1}})->kind, Kind::holes_overlap);
  EXPECT_THROW(validate(PolygonWithHoles{outer, {outside}}, "A"), InvalidArgument);
  EXPECT_NO_THROW(validate(PolygonWithHoles{outer, {h1}}, "A"));
}

}  // namespace
}  // namespace cspace
