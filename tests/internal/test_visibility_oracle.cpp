// SPDX-License-Identifier: MIT
// Completeness of the visibility graph against an oracle that shares none of its predicates:
// for every pair of boundary vertices, the segment is cut at every point where it meets the
// free region's boundary (CGAL's exact intersection), and each piece's midpoint is located in
// the region (CGAL's exact point-in-polygon). The pair is an edge exactly when every piece lies
// in the closed free region.
#include "boundary/boundary.hpp"
#include "detail/region_impl.hpp"

#include <cspace/visibility_graph.hpp>

#include <CGAL/intersections.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <set>

namespace cspace::detail {
namespace {

bool in_closed_region(const Region& free, const CPoint& m) {
  for (const CPolygonWithHoles& p : free.impl().polygons) {
    if (bounded_side(p, m) != CGAL::ON_UNBOUNDED_SIDE) return true;
  }
  return false;
}

bool segment_in_closed_region(const Region& free, const Boundary& b, const CPoint& p, const CPoint& q) {
  std::vector<CPoint> cuts{p, q};
  const CSegment s(p, q);
  for (const BoundaryEdge& e : b.edges()) {
    const CSegment edge(b.node(e.a).exact, b.node(e.b).exact);
    const auto x = CGAL::intersection(s, edge);
    if (!x) continue;
    if (const CPoint* point = boost::get<CPoint>(&*x)) {
      cuts.push_back(*point);
    } else if (const CSegment* overlap = boost::get<CSegment>(&*x)) {
      cuts.push_back(overlap->source());
      cuts.push_back(overlap->target());
    }
  }
  std::sort(cuts.begin(), cuts.end(), [&](const CPoint& u, const CPoint& v) {
    return CGAL::compare_distance_to_point(p, u, v) == CGAL::SMALLER;
  });
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (!in_closed_region(free, CGAL::midpoint(cuts[i], cuts[i + 1]))) return false;
  }
  return true;
}

// Small scenes full of degeneracies: integer rectangles and triangles that touch, share edges
// and overlap, so many triples of vertices are collinear.
Scene random_scene(std::mt19937_64& rng) {
  Scene s;
  s.bounds = ExactBox2{{Decimal(0), Decimal(0)}, {Decimal(10), Decimal(10)}};
  std::uniform_int_distribution<int> at(1, 8), size(1, 3), kind(0, 2), count(2, 5);
  const int n = count(rng);
  for (int k = 0; k < n; ++k) {
    const int x = at(rng), y = at(rng), w = size(rng), h = size(rng);
    Polygon p;
    auto pt = [](int px, int py) { return ExactPoint2{Decimal(px), Decimal(py)}; };
    switch (kind(rng)) {
      case 0: p = make_rectangle(Decimal(x), Decimal(y), Decimal(w), Decimal(h)); break;
      case 1: p = Polygon{{pt(x, y), pt(x + w, y), pt(x, y + h)}}; break;
      default: p = Polygon{{pt(x, y), pt(x + w, y + h), pt(x - 1, y + h)}}; break;
    }
    if (find_defect(p)) continue;
    // Keep obstacles inside the bounds (touching them is fine).
    const ExactBox2 box = bounding_box(p);
    if (box.min.x < Decimal(0) || box.min.y < Decimal(0) || box.max.x > Decimal(10) || box.max.y > Decimal(10)) continue;
    s.obstacles.push_back({"O" + std::to_string(k), {p, {}}});
  }
  return s;
}

TEST(VisibilityOracle, SweepAndNaiveFindExactlyTheSegmentsInTheClosedFreeRegion) {
  std::mt19937_64 rng(21);
  std::size_t pairs = 0, edges = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Scene s = random_scene(rng);
    // Every third scene in C-space: a small box robot at 30 degrees, so the free region's
    // vertices are rationals far from doubles (the predicates' exact fallbacks run).
    std::optional<Polygon> robot;
    if (trial % 3 == 0) robot = make_rectangle(Decimal::parse("-0.25"), Decimal::parse("-0.15"), Decimal::parse("0.5"), Decimal::parse("0.3"));
    for (VisibilityMethod method : {VisibilityMethod::sweep, VisibilityMethod::naive}) {
      const VisibilityGraph g(s, {method, robot, 30.0});
      const Region& free = g.free_region();
      const Boundary b(free);  // the same nodes, in the same order, as the graph's vertices
      ASSERT_EQ(b.nodes().size(), g.vertex_count()) << trial;
      const std::set<std::pair<std::size_t, std::size_t>> found(g.edges().begin(), g.edges().end());
      for (std::size_t i = 0; i < b.nodes().size(); ++i) {
        ASSERT_EQ(g.vertices()[i], Point2(b.nodes()[i].x, b.nodes()[i].y)) << trial;
        for (std::size_t j = i + 1; j < b.nodes().size(); ++j) {
          const bool visible = segment_in_closed_region(free, b, b.nodes()[i].exact, b.nodes()[j].exact);
          EXPECT_EQ(found.count({i, j}) == 1, visible)
              << "trial " << trial << ", " << (method == VisibilityMethod::sweep ? "sweep" : "naive") << ": "
              << b.nodes()[i].exact << " - " << b.nodes()[j].exact;
          ++pairs;
          edges += visible;
        }
      }
    }
  }
  std::printf("oracle: %zu vertex pairs compared, %zu visible\n", pairs, edges);
  // Both answers were exercised, many times.
  EXPECT_GT(edges, 2000u);
  EXPECT_GT(pairs - edges, 2000u);
}

}  // namespace
}  // namespace cspace::detail
