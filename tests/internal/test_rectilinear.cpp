// SPDX-License-Identifier: MIT
// The free space of a box minus rectangles by cover-count sweeps (box_minus_rectangles) against
// CGAL's Boolean operations (a sweep over an arrangement: no code shared with cover counting):
// the same point set, the same polygons with holes, the same corners with the same wedges.
#include "boundary/boundary.hpp"
#include "detail/cobstacle.hpp"
#include "detail/region_impl.hpp"

#include <cspace/region.hpp>
#include <cspace/scene.hpp>

#include <gtest/gtest.h>

#include <set>
#include <random>
#include <string>
#include <tuple>

namespace cspace::detail {
namespace {

Polygon rect(const Decimal& x, const Decimal& y, const Decimal& w, const Decimal& h) { return make_rectangle(x, y, w, h); }

// The corners of a region's boundary (nodes where it turns) with the directions of their wedges'
// rays, as text: what the path engines read from the boundary.
std::multiset<std::string> corners(const Region& free) {
  const Boundary b(free);
  std::multiset<std::string> out;
  for (const BoundaryNode& n : b.nodes()) {
    for (std::size_t w = 0; w < n.wedges.size(); ++w) {
      if (n.turns[w] == 0) continue;
      const auto dir = [&](int other) {
        const CPoint& o = b.node(other).exact;
        return std::to_string(CGAL::sign(o.x() - n.exact.x())) + std::to_string(CGAL::sign(o.y() - n.exact.y()));
      };
      out.insert(std::to_string(n.x) + "," + std::to_string(n.y) + ":" + dir(n.wedges[w].first) + dir(n.wedges[w].second));
    }
  }
  return out;
}

// Per polygon (in a canonical order) its number of holes and its corner count.
std::multiset<std::pair<std::size_t, std::size_t>> shapes(const Region& r) {
  std::multiset<std::pair<std::size_t, std::size_t>> out;
  for (const CPolygonWithHoles& p : r.impl().polygons) {
    std::size_t turning = 0;
    auto count = [&](const CPolygon& ring) {
      for (std::size_t k = 0; k < ring.size(); ++k) {
        const CPoint& a = ring[(k + ring.size() - 1) % ring.size()];
        const CPoint& b = ring[k];
        const CPoint& c = ring[(k + 1) % ring.size()];
        if (CGAL::orientation(a, b, c) != CGAL::COLLINEAR) ++turning;
      }
    };
    count(p.outer_boundary());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) count(*h);
    out.emplace(p.number_of_holes(), turning);
  }
  return out;
}

// Both front ends (C-obstacle regions; a scene's decimals, with the box as bounds and, every
// other time, as an enclosure too) against CGAL's Boolean operations.
void expect_same(const std::array<int, 4>& box, const std::vector<Polygon>& rects, const std::string& what) {
  SCOPED_TRACE(what);
  const auto& [x0, y0, x1, y1] = box;
  const Polygon frame_polygon = rect(x0, y0, x1 - x0, y1 - y0);
  const Region frame(frame_polygon);
  std::vector<Region> blocked;
  Scene scene;
  scene.bounds = ExactBox2{{Decimal(x0), Decimal(y0)}, {Decimal(x1), Decimal(y1)}};
  if (rects.size() % 2 == 0) scene.enclosures.push_back(frame_polygon);
  for (std::size_t i = 0; i < rects.size(); ++i) {
    blocked.emplace_back(rects[i]);
    scene.obstacles.push_back({"r" + std::to_string(i), PolygonWithHoles{rects[i], {}}});
  }
  const Region oracle = frame.subtracted(Region::union_of(blocked));
  const auto expected_shapes = shapes(oracle);
  const auto expected_corners = corners(oracle);
  const std::optional<Region> from_scene = box_minus_rectangles(scene);
  ASSERT_TRUE(from_scene.has_value());
  EXPECT_EQ(shapes(*from_scene), expected_shapes);
  EXPECT_EQ(corners(*from_scene), expected_corners);
  const std::optional<Region> fast = box_minus_rectangles(frame, blocked);
  ASSERT_TRUE(fast.has_value());
  EXPECT_EQ(fast->components(), oracle.components());
  EXPECT_TRUE(fast->subtracted(oracle).empty());
  EXPECT_TRUE(oracle.subtracted(*fast).empty());
  EXPECT_EQ(shapes(*fast), shapes(oracle));
  EXPECT_EQ(corners(*fast), corners(oracle));
}

TEST(BoxMinusRectangles, RandomBlockedCellGrids) {
  // Cells blocked at random (many diagonal contacts: pinches of one face and of two), runs of a
  // row merged as cspace-convert merges them, some rectangles sticking out of the box.
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 150; ++trial) {
    const int w = 3 + static_cast<int>(rng() % 9), h = 3 + static_cast<int>(rng() % 9);
    const double p = 0.2 + 0.1 * static_cast<double>(rng() % 5);
    std::bernoulli_distribution blocked_cell(p);
    std::vector<Polygon> blocked;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w;) {
        if (!blocked_cell(rng)) {
          ++x;
          continue;
        }
        int run = 1;
        while (x + run < w && blocked_cell(rng)) ++run;
        blocked.push_back(rect(Decimal(x), Decimal(y), Decimal(run), Decimal(1)));
        x += run;
      }
    }
    if (trial % 5 == 0) blocked.push_back(rect(Decimal(-2), Decimal(1), Decimal(3), Decimal(1)));
    if (blocked.empty()) continue;
    expect_same({0, 0, w, h}, blocked, "grid trial " + std::to_string(trial));
  }
}

TEST(BoxMinusRectangles, RandomOverlappingRectanglesWithDecimals) {
  // Overlapping, nested, touching and repeated rectangles at coordinates in tenths (not doubles).
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 120; ++trial) {
    std::vector<Polygon> blocked;
    const int n = 1 + static_cast<int>(rng() % 12);
    for (int i = 0; i < n; ++i) {
      const auto tenth = [&](int lo, int span) { return Decimal::parse(std::to_string(lo + static_cast<int>(rng() % static_cast<unsigned>(span))) + "e-1"); };
      blocked.push_back(rect(tenth(-5, 60), tenth(-5, 60), tenth(1, 30), tenth(1, 30)));
      if (rng() % 6 == 0) blocked.push_back(blocked.back());
    }
    expect_same({0, 0, 5, 5}, blocked, "rectangles trial " + std::to_string(trial));
  }
}

TEST(BoxMinusRectangles, ScatteredRectangles) {
  // Rectangles at nearly all distinct coordinates (sixteenths): overlapping, nested, crossing,
  // touching.
  std::mt19937_64 rng(23);
  for (int trial = 0; trial < 25; ++trial) {
    std::vector<Polygon> blocked;
    const int n = 20 + static_cast<int>(rng() % 200);
    auto sixteenths = [&](int lo, int span) {
      const int v = lo + static_cast<int>(rng() % static_cast<unsigned>(span));
      return Decimal::from_double(v / 16.0);
    };
    for (int i = 0; i < n; ++i) blocked.push_back(rect(sixteenths(-40, 1700), sixteenths(-40, 1700), sixteenths(1, 200), sixteenths(1, 200)));
    expect_same({0, 0, 100, 100}, blocked, "scattered trial " + std::to_string(trial));
  }
}

TEST(BoxMinusRectangles, DeclinesWhatItCannotDo) {
  // A triangle among the obstacles.
  // 400 disjoint squares on a diagonal: one polygon with 400 holes.
  std::vector<Region> spread;
  for (int i = 1; i <= 400; ++i) spread.emplace_back(rect(Decimal(i), Decimal(i), Decimal::parse("0.5"), Decimal::parse("0.5")));
  const auto swept = box_minus_rectangles(Region(rect(0, 0, 600, 600)), spread);
  ASSERT_TRUE(swept);
  EXPECT_EQ(swept->components(), 1u);
  EXPECT_EQ(swept->impl().polygons[0].number_of_holes(), 400u);
  EXPECT_EQ(shapes(*swept), shapes(Region(rect(0, 0, 600, 600)).subtracted(Region::union_of(spread))));
  // Not a rectangle as the workspace: a triangle.
  EXPECT_FALSE(box_minus_rectangles(Region(Polygon{{{Decimal(0), Decimal(0)}, {Decimal(9), Decimal(0)}, {Decimal(0), Decimal(9)}}}),
                                    {Region(rect(1, 1, 1, 1))})
                   .has_value());
  std::vector<Region> triangle{Region(Polygon{{{Decimal(1), Decimal(1)}, {Decimal(2), Decimal(1)}, {Decimal(1), Decimal(2)}}})};
  EXPECT_FALSE(box_minus_rectangles(Region(rect(0, 0, 10, 10)), triangle).has_value());
  // A scene with a triangle, or with two enclosures: the general operations.
  Scene scene;
  scene.bounds = ExactBox2{{Decimal(0), Decimal(0)}, {Decimal(10), Decimal(10)}};
  scene.obstacles.push_back({"t", PolygonWithHoles{Polygon{{{Decimal(1), Decimal(1)}, {Decimal(2), Decimal(1)}, {Decimal(1), Decimal(2)}}}, {}}});
  EXPECT_FALSE(box_minus_rectangles(scene).has_value());
  scene.obstacles = {{"r", PolygonWithHoles{rect(1, 1, 1, 1), {}}}};
  EXPECT_TRUE(box_minus_rectangles(scene).has_value());
  scene.enclosures = {rect(0, 0, 4, 4), rect(5, 5, 4, 4)};
  EXPECT_FALSE(box_minus_rectangles(scene).has_value());
  // Everything covered: the empty region.
  std::vector<Region> all{Region(rect(Decimal(-1), Decimal(-1), Decimal(12), Decimal(12)))};
  const auto none = box_minus_rectangles(Region(rect(0, 0, 10, 10)), all);
  ASSERT_TRUE(none.has_value());
  EXPECT_TRUE(none->empty());
}

}  // namespace
}  // namespace cspace::detail
