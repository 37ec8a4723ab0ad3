// SPDX-License-Identifier: MIT
#include <cspace/error.hpp>
#include <cspace/polygon.hpp>

#include <gtest/gtest.h>

#include <random>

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

// --- how the rings of a polygon with holes sit together, against a brute-force oracle ------
// The oracle shares no predicate with the library: exact Decimal arithmetic, every pair of
// edges, and crossing-number point location.

int orient(const ExactPoint2& a, const ExactPoint2& b, const ExactPoint2& c) {
  return ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)).sign();
}
bool on_segment(const ExactPoint2& a, const ExactPoint2& b, const ExactPoint2& q) {
  return orient(a, b, q) == 0 && std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= q.y && q.y <= std::max(a.y, b.y);
}
bool segments_meet(const ExactPoint2& a, const ExactPoint2& b, const ExactPoint2& c, const ExactPoint2& d) {
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return on_segment(a, b, c) || on_segment(a, b, d) || on_segment(c, d, a) || on_segment(c, d, b);
}
bool rings_meet(const Polygon& p, const Polygon& q) {
  const std::size_t n = p.vertices.size(), m = q.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < m; ++j) {
      if (segments_meet(p.vertices[i], p.vertices[(i + 1) % n], q.vertices[j], q.vertices[(j + 1) % m])) return true;
    }
  }
  return false;
}
// Strictly inside (the point is not on the ring: rings_meet was checked first).
bool inside(const Polygon& ring, const ExactPoint2& q) {
  bool in = false;
  const std::size_t n = ring.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const ExactPoint2& a = ring.vertices[i];
    const ExactPoint2& b = ring.vertices[(i + 1) % n];
    if ((a.y > q.y) != (b.y > q.y)) {
      // Crossing to the right of q: the edge's point at height q.y has x > q.x.
      const int o = orient(a, b, q);
      if ((o > 0) == (b.y > a.y)) in = !in;
    }
  }
  return in;
}
bool oracle_valid(const PolygonWithHoles& p) {
  for (std::size_t h = 0; h < p.holes.size(); ++h) {
    if (rings_meet(p.holes[h], p.outer) || !inside(p.outer, p.holes[h].vertices[0])) return false;
    for (std::size_t k = 0; k < h; ++k) {
      if (rings_meet(p.holes[h], p.holes[k]) || inside(p.holes[k], p.holes[h].vertices[0]) ||
          inside(p.holes[h], p.holes[k].vertices[0])) {
        return false;
      }
    }
  }
  return true;
}

Polygon random_ring(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> at(-2, 22), size(1, 6), shape(0, 2);
  const int x = at(rng), y = at(rng), w = size(rng), h = size(rng);
  auto pt = [](int px, int py) { return ExactPoint2{Decimal(px), Decimal(py)}; };
  switch (shape(rng)) {
    case 0: return Polygon{{pt(x, y), pt(x + w, y), pt(x + w, y + h), pt(x, y + h)}};
    case 1: return Polygon{{pt(x, y), pt(x, y + h), pt(x + w, y)}};  // clockwise triangle
    default: return Polygon{{pt(x, y), pt(x + w, y + h), pt(x, y + 2 * h), pt(x + w, y + h / 2 + 1)}};
  }
}

TEST(Polygon, HoleSweepAgreesWithBruteForce) {
  std::mt19937_64 rng(31);
  const Polygon frame = poly({{"0", "0"}, {"20", "0"}, {"20", "20"}, {"14", "20"}, {"10", "12"}, {"6", "20"}, {"0", "20"}});
  int valid = 0, invalid = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    PolygonWithHoles p{frame, {}};
    const int holes = 1 + trial % 7;
    for (int k = 0; k < holes; ++k) {
      Polygon r = random_ring(rng);
      if (!find_defect(r)) p.holes.push_back(std::move(r));
    }
    if (p.holes.empty()) continue;
    const bool expected = oracle_valid(p);
    const auto defect = find_defect(p);
    ASSERT_EQ(!defect, expected) << "trial " << trial << (defect ? ": " + defect->message : std::string());
    if (defect) {
      EXPECT_TRUE(defect->kind == Kind::hole_outside || defect->kind == Kind::holes_overlap) << defect->message;
      ASSERT_GE(defect->ring, 1u);
      // The hole it names really is in trouble: against the outer ring or some other hole.
      PolygonWithHoles alone{frame, {p.holes[defect->ring - 1]}};
      bool trouble = !oracle_valid(alone);
      for (std::size_t k = 0; k < p.holes.size() && !trouble; ++k) {
        if (k + 1 == defect->ring) continue;
        trouble = !oracle_valid(PolygonWithHoles{frame, {p.holes[defect->ring - 1], p.holes[k]}});
      }
      EXPECT_TRUE(trouble) << "trial " << trial << ": " << defect->message;
    }
    (expected ? valid : invalid)++;
  }
  // Both verdicts are exercised, touching and nesting included.
  EXPECT_GT(valid, 200);
  EXPECT_GT(invalid, 300);
}

TEST(Polygon, TenThousandHolesAreCheckedOnce) {
  // A 100 x 100 lattice of unit squares two units apart: valid; then one hole moved onto its
  // neighbour's corner, and one nested inside another: each is found and named.
  PolygonWithHoles p{make_rectangle(Decimal(0), Decimal(0), Decimal(201), Decimal(201)), {}};
  for (int i = 0; i < 100; ++i) {
    for (int j = 0; j < 100; ++j) p.holes.push_back(make_rectangle(Decimal(2 * i + 1), Decimal(2 * j + 1), Decimal(1), Decimal(1)));
  }
  EXPECT_FALSE(find_defect(p).has_value());
  PolygonWithHoles touching = p;
  touching.holes[5050] = make_rectangle(Decimal(2 * 50 + 2), Decimal(2 * 50 + 2), Decimal(1), Decimal(1));
  const auto d = find_defect(touching);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->kind, Kind::holes_overlap);
  // Hole 5051 (index 5050) now shares a corner with hole 5052 above it.
  EXPECT_NE(d->message.find("5051"), std::string::npos) << d->message;
  PolygonWithHoles nested = p;
  nested.holes.push_back(make_rectangle(Decimal::parse("101.25"), Decimal::parse("101.25"), Decimal::parse("0.5"), Decimal::parse("0.5")));
  const auto n = find_defect(nested);
  ASSERT_TRUE(n.has_value());
  EXPECT_EQ(n->kind, Kind::holes_overlap);
  EXPECT_EQ(n->ring, 10001u);
  EXPECT_EQ(n->message, "hole 10001 lies inside hole 5051");
}

TEST(Polygon, LocatePointIsExactOnRingsAndHoles) {
  const PolygonWithHoles ring{poly({{"0", "0"}, {"0.3", "0"}, {"0.3", "0.3"}, {"0", "0.3"}}),
                              {poly({{"0.1", "0.1"}, {"0.1", "0.2"}, {"0.2", "0.2"}, {"0.2", "0.1"}})}};
  auto at = [](const char* x, const char* y) { return ExactPoint2{Decimal::parse(x), Decimal::parse(y)}; };
  EXPECT_EQ(locate_point(ring, at("0.05", "0.05")), PointSide::inside);
  EXPECT_EQ(locate_point(ring, at("0.3", "0.15")), PointSide::boundary);  // exactly on the right edge
  EXPECT_EQ(locate_point(ring, at("0.30000000000000001", "0.15")), PointSide::outside);
  EXPECT_EQ(locate_point(ring, at("0.15", "0.15")), PointSide::outside);  // in the hole
  EXPECT_EQ(locate_point(ring, at("0.1", "0.15")), PointSide::boundary);  // on the hole's ring
  EXPECT_EQ(locate_point(ring.outer, at("0.15", "0.15")), PointSide::inside);  // the ring alone
  EXPECT_EQ(locate_point(reversed(ring.outer), at("0.15", "0.15")), PointSide::inside);
}

}  // namespace
}  // namespace cspace
