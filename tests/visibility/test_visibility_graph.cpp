// SPDX-License-Identifier: MIT
#include <cspace/error.hpp>
#include <cspace/scene_io.hpp>
#include <cspace/visibility_graph.hpp>

#include "cspace/random_polygons.hpp"
#include "visibility/random_scenes.hpp"
#include "trials.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

namespace cspace {
namespace {

const std::string kData = CSPACE_DATA_DIR;

ExactPoint2 pt(const char* x, const char* y) { return {Decimal::parse(x), Decimal::parse(y)}; }

double length_of(const Scene& s, VisibilityMethod method = VisibilityMethod::sweep,
                 SearchAlgorithm search = SearchAlgorithm::astar) {
  const VisibilityGraph g(s, {method, {}, 0.0});
  const ShortestPath p = g.shortest_path(s.start->position, s.goal->position, search);
  return p.status == PathStatus::found ? p.length : -1.0;
}

TEST(VisibilityGraph, WriteUpEnvironmentsHaveTheirHandDerivedLengths) {
  // Environment 1: around A's lower-right corner (4,3) and B's upper-left corner (6,7):
  // (1,1)-(4,3)-(6,7)-(9,9) = sqrt(13) + sqrt(20) + sqrt(13).
  const Scene env1 = read_scene_file(kData + "/env1.scene");
  EXPECT_NEAR(length_of(env1), 2 * std::sqrt(13.0) + std::sqrt(20.0), 1e-12);
  // Environment 2: (1,1)-(3,2)-(8,5)-(9,9) = sqrt(5) + sqrt(34) + sqrt(17).
  const Scene env2 = read_scene_file(kData + "/env2.scene");
  EXPECT_NEAR(length_of(env2), std::sqrt(5.0) + std::sqrt(34.0) + std::sqrt(17.0), 1e-12);
  for (const Scene* s : {&env1, &env2}) {
    for (auto m : {VisibilityMethod::naive, VisibilityMethod::reduced}) {
      for (auto a : {SearchAlgorithm::dijkstra, SearchAlgorithm::astar}) {
        EXPECT_NEAR(length_of(*s, m, a), length_of(*s), 1e-12);
      }
    }
  }
}

TEST(VisibilityGraph, HandComputedDegenerateCases) {
  // Around a square: over its top edge, sqrt(5) + 2 + sqrt(5).
  EXPECT_NEAR(length_of(parse_scene("bounds 0 0 10 10\nrect A 4 4 2 2\nstart 2 5\ngoal 8 5\n")),
              2 + 2 * std::sqrt(5.0), 1e-12);
  // Through the point where two squares meet at a corner: straight, 2 sqrt(2).
  EXPECT_NEAR(length_of(parse_scene("bounds -3 -3 5 5\nrect A 0 0 1 1\nrect B 1 1 1 1\nstart 0 2\ngoal 2 0\n")),
              2 * std::sqrt(2.0), 1e-12);
  // Along a shared edge: blocked (the union has no edge there), around: sqrt(2) + 1 + sqrt(2).
  EXPECT_NEAR(length_of(parse_scene("bounds -3 -3 5 5\nrect A 0 0 1 1\nrect B 1 0 1 1\nstart 1 -1\ngoal 1 2\n")),
              1 + 2 * std::sqrt(2.0), 1e-12);
  // Start on an edge: straight out (2), or around the square (1 + 2 + sqrt(5)).
  EXPECT_NEAR(length_of(parse_scene("bounds -5 -5 5 5\nrect A 0 0 2 2\nstart 2 1\ngoal 4 1\n")), 2.0, 1e-12);
  EXPECT_NEAR(length_of(parse_scene("bounds -5 -5 5 5\nrect A 0 0 2 2\nstart 2 1\ngoal -2 1\n")),
              3 + std::sqrt(5.0), 1e-12);
  // Along an obstacle's edge from one corner to the next: allowed, length 2.
  EXPECT_NEAR(length_of(parse_scene("bounds -5 -5 5 5\nrect A 0 0 2 2\nstart 0 0\ngoal 2 0\n")), 2.0, 1e-12);
  // Collinear corners: a row of squares; the path runs along their tops.
  EXPECT_NEAR(length_of(parse_scene("bounds -5 -5 12 5\nrect A 0 0 1 1\nrect B 2 0 1 1\nrect C 4 0 1 1\n"
                                    "start -1 1\ngoal 6 1\n")),
              7.0, 1e-12);
  // Along the bounds: start and goal on the boundary of the workspace.
  EXPECT_NEAR(length_of(parse_scene("bounds 0 0 4 4\nrect A 1 0 2 3\nstart 0 0\ngoal 4 0\n")),
              2 * std::sqrt(1 + 9.0) + 2, 1e-12);
}

TEST(VisibilityGraph, GoalInsideAClosedRingIsUnreachable) {
  for (const char* text : {"bounds -2 -2 8 8\nobstacle ring 0 0 6 0 6 6 0 6\nhole ring 2 2 4 2 4 4 2 4\n"
                           "start -1 -1\ngoal 3 3\n",
                           // Four walls meeting at their ends: a ring only after the union.
                           "bounds -2 -2 8 8\nrect s 0 0 6 1\nrect e 5 1 1 5\nrect n 0 5 5 1\nrect w 0 1 1 4\n"
                           "start -1 -1\ngoal 3 3\n"}) {
    const Scene s = parse_scene(text);
    for (auto m : {VisibilityMethod::naive, VisibilityMethod::sweep, VisibilityMethod::reduced}) {
      const VisibilityGraph g(s, {m, {}, 0.0});
      for (auto a : {SearchAlgorithm::dijkstra, SearchAlgorithm::astar}) {
        const ShortestPath p = g.shortest_path(s.start->position, s.goal->position, a);
        EXPECT_EQ(p.status, PathStatus::no_path);
        EXPECT_TRUE(p.points.empty());
      }
    }
  }
}

TEST(VisibilityGraph, PointsOutsideTheFreeRegionAreStatusesThatNameWhy) {
  const Scene s = parse_scene("bounds 0 0 10 10\nrect A 4 4 2 2\nrect B 7 7 1 1\n");
  const VisibilityGraph g(s);
  const ShortestPath in_a = g.shortest_path(pt("5", "5"), pt("1", "1"));
  EXPECT_EQ(in_a.status, PathStatus::start_blocked);
  EXPECT_EQ(in_a.reason, "start (5, 5) is inside obstacle 'A'");
  EXPECT_EQ(in_a.obstacle, std::optional<std::size_t>(0));
  EXPECT_TRUE(in_a.points.empty());
  const ShortestPath in_b = g.shortest_path(pt("1", "1"), pt("7.5", "7.5"));
  EXPECT_EQ(in_b.status, PathStatus::goal_blocked);
  EXPECT_EQ(in_b.obstacle, std::optional<std::size_t>(1));
  const ShortestPath beyond = g.shortest_path(pt("1", "1"), pt("11", "1"));
  EXPECT_EQ(beyond.status, PathStatus::goal_outside);
  EXPECT_NE(beyond.reason.find("goal (11, 1) is outside the free region"), std::string::npos) << beyond.reason;
  EXPECT_FALSE(beyond.obstacle.has_value());
  EXPECT_EQ(g.shortest_path(pt("-1", "5"), pt("1", "1")).status, PathStatus::start_outside);
  // Both bad: the start is reported.
  EXPECT_EQ(g.shortest_path(pt("5", "5"), pt("11", "1")).status, PathStatus::start_blocked);
  EXPECT_EQ(g.shortest_path(pt("4", "5"), pt("10", "10")).status, PathStatus::found);  // boundary points are fine
  // On the edge two obstacles share: inside their union, so blocked (not "outside").
  const Scene pair = parse_scene("bounds 0 0 10 10\nrect A 2 2 2 2\nrect B 4 2 2 2\n");
  const ShortestPath seam = VisibilityGraph(pair).shortest_path(pt("4", "3"), pt("9", "9"));
  EXPECT_EQ(seam.status, PathStatus::start_blocked);
  EXPECT_NE(seam.reason.find("inside their union"), std::string::npos) << seam.reason;
  // A robot as wide as the bounds fits only with zero clearance: blocked; one beyond them: outside.
  const Polygon wide = make_rectangle(Decimal(-5), Decimal::parse("-0.5"), Decimal(10), Decimal(1));
  const VisibilityGraph tight(parse_scene("bounds 0 0 10 10\n"), {VisibilityMethod::sweep, wide, 0.0});
  EXPECT_EQ(tight.shortest_path(pt("5", "0.5"), pt("5", "9.5")).status, PathStatus::start_blocked);
  EXPECT_EQ(tight.shortest_path(pt("5", "-1"), pt("5", "9.5")).status, PathStatus::start_outside);
  // The names of the statuses are the vocabulary of every app's JSON, and read back.
  for (PathStatus st : {PathStatus::found, PathStatus::no_path, PathStatus::start_blocked, PathStatus::goal_blocked,
                        PathStatus::start_outside, PathStatus::goal_outside, PathStatus::limit_reached}) {
    EXPECT_EQ(path_status_from_string(to_string(st)), st) << to_string(st);
  }
  EXPECT_EQ(std::string(to_string(PathStatus::start_blocked)), "start_blocked");
  EXPECT_FALSE(path_status_from_string("reached").has_value());
}

TEST(VisibilityGraph, CSpaceModePlansForTheRobotsReferencePoint) {
  const Polygon box = read_scene_file(kData + "/robots/box.scene").robot->shape;
  const Scene s = parse_scene("bounds 0 0 10 10\nrect A 4 4 2 2\nstart 2 5\ngoal 8 5\n");
  // Q_A = [3.5, 6.5] x [3.75, 6.25]: over its top, 2 sqrt(1.5² + 1.25²) + 3.
  const VisibilityGraph g(s, {VisibilityMethod::sweep, box, 0.0});
  const ShortestPath p = g.shortest_path(s.start->position, s.goal->position);
  ASSERT_EQ(p.status, PathStatus::found);
  EXPECT_NEAR(p.length, 3 + 2 * std::sqrt(1.5 * 1.5 + 1.25 * 1.25), 1e-12);
  // Through the 0.3-wide slot between the walls of data/narrow-gap.scene: a point goes
  // straight up (length 8); the box cannot (its C-obstacles merge into [1.5, 6.8] x
  // [1.75, 8.25]) and goes around: 6.5 + 2 sqrt(2.65² + 0.75²).
  const Scene gap = read_scene_file(kData + "/narrow-gap.scene");
  const ExactPoint2 below = pt("4.15", "1"), above = pt("4.15", "9");
  EXPECT_NEAR(VisibilityGraph(gap).shortest_path(below, above).length, 8.0, 1e-12);
  const VisibilityGraph cg(gap, {VisibilityMethod::reduced, gap.robot->shape, 0.0});
  const ShortestPath around = cg.shortest_path(below, above);
  ASSERT_EQ(around.status, PathStatus::found);
  EXPECT_NEAR(around.length, 6.5 + 2 * std::sqrt(2.65 * 2.65 + 0.75 * 0.75), 1e-12);
  const ShortestPath overlapping = cg.shortest_path(pt("1.6", "5"), gap.goal->position);  // the box would overlap 'left'
  EXPECT_EQ(overlapping.status, PathStatus::start_blocked);
  EXPECT_NE(overlapping.reason.find("inside the C-obstacle of 'left'"), std::string::npos) << overlapping.reason;
}

using test::random_scene;

TEST(VisibilityGraph, SweepAndNaiveGiveIdenticalEdgesOnRandomDegenerateScenes) {
  std::mt19937_64 rng(42);
  std::size_t edges = 0, pinches = 0;
  const int n = test::trials(300);
  for (int trial = 0; trial < n; ++trial) {
    const Scene s = random_scene(rng, trial);
    const VisibilityGraph naive(s, {VisibilityMethod::naive, {}, 0.0});
    const VisibilityGraph sweep(s, {VisibilityMethod::sweep, {}, 0.0});
    ASSERT_EQ(naive.vertex_count(), sweep.vertex_count()) << trial;
    EXPECT_EQ(naive.edges(), sweep.edges()) << trial << "\n" << format_scene(s);
    edges += sweep.edge_count();
    // Edge midpoints lie in the closed free region: no edge cuts through an obstacle (every
    // 7th edge, as each probe is a Boolean operation).
    const Region& free = sweep.free_region();
    for (std::size_t k = trial % 7; k < sweep.edges().size(); k += 7) {
      const auto& [u, v] = sweep.edges()[k];
      const Point2 mid = (sweep.vertices()[u] + sweep.vertices()[v]) / 2;
      const Decimal x = Decimal::from_double(mid.x()), y = Decimal::from_double(mid.y());
      const Decimal e = Decimal::parse("1e-9");
      const Region probe = Region::box({{x - e, y - e}, {x + e, y + e}});
      EXPECT_GT(probe.intersected(free).area(), 0.0) << trial;
    }
    pinches += trial % 4 == 2;
  }
  EXPECT_GT(edges, 10000u * static_cast<std::size_t>(n) / 300);
  EXPECT_GT(pinches, 50u * static_cast<std::size_t>(n) / 300);
}

TEST(VisibilityGraph, ReducedAndFullGraphsGiveTheSameShortestPaths) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> where(0.0, 12.0);
  int found = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const Scene s = random_scene(rng, trial);
    const VisibilityGraph full(s, {VisibilityMethod::sweep, {}, 0.0});
    const VisibilityGraph reduced(s, {VisibilityMethod::reduced, {}, 0.0});
    EXPECT_LE(reduced.edge_count(), full.edge_count());
    for (int q = 0; q < 5; ++q) {
      const ExactPoint2 a{test::decimal(where(rng), 1), test::decimal(where(rng), 1)};
      const ExactPoint2 b{test::decimal(where(rng), 1), test::decimal(where(rng), 1)};
      const ShortestPath pf = full.shortest_path(a, b, SearchAlgorithm::dijkstra);
      const ShortestPath pa = full.shortest_path(a, b, SearchAlgorithm::astar);
      const ShortestPath pr = reduced.shortest_path(a, b, SearchAlgorithm::astar);
      ASSERT_EQ(pf.status, pa.status);
      ASSERT_EQ(pf.status, pr.status) << trial;
      if (pf.status != PathStatus::found) continue;  // no path, or a random point in an obstacle
      ++found;
      EXPECT_NEAR(pf.length, pa.length, 1e-9) << trial;
      EXPECT_NEAR(pf.length, pr.length, 1e-9) << trial << "\n" << format_scene(s);
      EXPECT_LE(pa.settled, pf.settled);
    }
  }
  EXPECT_GT(found, 200);
}

TEST(VisibilityGraph, ThreadsBuildTheSameGraphAndQueriesRunConcurrently) {
  // 300 random stars: enough vertices (> 256) for the build to use its worker threads.
  std::mt19937_64 rng(5);
  Scene s;
  s.bounds = ExactBox2{pt("0", "0"), pt("60", "60")};
  for (int i = 0; i < 36; ++i) {
    s.obstacles.push_back({"S" + std::to_string(i), {test::random_star(rng, 5 + 10 * (i % 6), 5 + 10 * (i / 6), 9, 1.5, 4.0), {}}});
  }
  VisibilityOptions one;
  one.threads = 1;
  VisibilityOptions many;
  many.threads = 4;
  const VisibilityGraph serial(s, one), parallel(s, many);
  ASSERT_GT(serial.vertex_count(), 256u);
  EXPECT_EQ(serial.edges(), parallel.edges());
  // Queries from two threads at once on one graph give what they give one after another.
  std::vector<std::pair<ExactPoint2, ExactPoint2>> queries;
  std::uniform_int_distribution<int> coordinate(1, 599);
  while (queries.size() < 40) {
    const ExactPoint2 a{Decimal(coordinate(rng)) * Decimal::parse("0.1"), Decimal(coordinate(rng)) * Decimal::parse("0.1")};
    const ExactPoint2 b{Decimal(coordinate(rng)) * Decimal::parse("0.1"), Decimal(coordinate(rng)) * Decimal::parse("0.1")};
    queries.emplace_back(a, b);
  }
  std::vector<ShortestPath> expected;
  for (const auto& [a, b] : queries) expected.push_back(parallel.shortest_path(a, b));
  std::vector<ShortestPath> got(queries.size());
  auto run = [&](std::size_t first) {
    for (std::size_t i = first; i < queries.size(); i += 2) got[i] = parallel.shortest_path(queries[i].first, queries[i].second);
  };
  std::thread other(run, 1);
  run(0);
  other.join();
  int found = 0;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    EXPECT_EQ(got[i].status, expected[i].status) << i;
    EXPECT_EQ(got[i].length, expected[i].length) << i;
    EXPECT_EQ(got[i].points, expected[i].points) << i;
    found += got[i].status == PathStatus::found;
  }
  EXPECT_GT(found, 10);  // not only blocked starts
}

// Queries whose start or goal is a boundary vertex: the sweep sees the query point and the
// vertex as two targets at one point, and must give both the answer of the one segment. The
// naive method joins its queries by the naive test, so the two must agree on every query.
TEST(VisibilityGraph, QueriesAtBoundaryVerticesAgreeWithTheNaiveOracle) {
  // A goal at the corner of a sealed pocket, seen along a boundary that runs through a wall:
  // there is no path (a sweep that lost the chain of collinear vertices went straight through).
  const Scene pocket = parse_scene(
      "bounds 0 0 40 40\nrect A 1 14 29 0.5\nobstacle L 2 5 3 5 4 14 2.5 14\nrect F 2 4 23 1\n"
      "rect Rw 24 5 1 9\nobstacle T 9 14 11 14 10 13\n");
  for (VisibilityMethod m : {VisibilityMethod::sweep, VisibilityMethod::naive, VisibilityMethod::reduced}) {
    EXPECT_EQ(VisibilityGraph(pocket, {m, {}, 0.0}).shortest_path(pt("1.5", "14"), pt("9", "14")).status, PathStatus::no_path);
  }
  // Past a triangle whose corner lies on the ray: round it, not through it.
  const Scene pass = parse_scene("bounds 0 0 40 40\nrect A 1 14 22 0.5\nobstacle D 2 13 4 14 3 15\n");
  const ShortestPath around = VisibilityGraph(pass).shortest_path(pt("1.5", "14"), pt("23", "14"));
  ASSERT_EQ(around.status, PathStatus::found);
  EXPECT_NEAR(around.length, std::hypot(0.5, 1.0) + std::hypot(21.0, 1.0), 1e-12);
  std::mt19937_64 rng(17);
  int found = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const Scene s = random_scene(rng, trial);
    const VisibilityGraph sweep(s, {VisibilityMethod::sweep, {}, 0.0});
    const VisibilityGraph naive(s, {VisibilityMethod::naive, {}, 0.0});
    const auto& v = sweep.vertices();
    std::uniform_int_distribution<std::size_t> pick(0, v.size() - 1);
    for (int q = 0; q < 6; ++q) {
      const Point2 a = v[pick(rng)], b = v[pick(rng)];
      const ExactPoint2 ea{Decimal::from_double(a.x()), Decimal::from_double(a.y())};
      const ExactPoint2 eb{Decimal::from_double(b.x()), Decimal::from_double(b.y())};
      const ShortestPath ps = sweep.shortest_path(ea, eb), pn = naive.shortest_path(ea, eb);
      ASSERT_EQ(ps.status, pn.status) << trial << "\n" << format_scene(s);
      if (ps.status != PathStatus::found) continue;
      ++found;
      EXPECT_NEAR(ps.length, pn.length, 1e-9) << trial << ": " << a.transpose() << " -> " << b.transpose() << "\n" << format_scene(s);
    }
  }
  EXPECT_GT(found, 400);  // most queries have a path: the lengths were compared
}

}  // namespace
}  // namespace cspace
