// SPDX-License-Identifier: MIT
// The navigation mesh against the visibility graph (A* on the full graph is the oracle), for
// both pinch models, on random scenes, the shipped worlds and a MovingAI map.
#include <cspace/error.hpp>
#include <cspace/grid.hpp>
#include <cspace/navigation_mesh.hpp>
#include <cspace/scene_io.hpp>
#include <cspace/visibility_graph.hpp>

#include "cspace/random_polygons.hpp"
#include "trials.hpp"
#include "visibility/random_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <thread>

namespace cspace {
namespace {

const std::string kData = CSPACE_DATA_DIR;
const std::string kTestData = CSPACE_TEST_DATA_DIR;
using test::point;

// Same status, and the same length to 1e-9 relative (both are the double nearest the exact
// length of a shortest path; two shortest paths can differ in the last digits only when their
// exact lengths are within rounding of each other).
void expect_same(const ShortestPath& mesh, const ShortestPath& graph, const std::string& what) {
  ASSERT_EQ(mesh.status, graph.status) << what << "\nmesh: " << mesh.reason << "\ngraph: " << graph.reason;
  if (graph.status != PathStatus::found) return;
  EXPECT_NEAR(mesh.length, graph.length, 1e-9 * graph.length) << what;  // relative: scenes of 1e-200 too
  ASSERT_GE(mesh.points.size(), 2u) << what;
}

// A random grid of blocked cells as a polygon map: pinches wherever two blocked cells meet
// diagonally, long collinear walls, enclosed pockets.
Scene random_grid_scene(std::mt19937_64& rng, int w, int h, double blocked) {
  GridMap grid(w, h);
  std::bernoulli_distribution is_blocked(blocked);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) grid.set_blocked(x, y, is_blocked(rng));
  }
  return polygon_map(grid);
}

// Obstacles with holes, islands in the holes, an L-shaped enclosure: what random_scene lacks.
Scene holes_scene(std::mt19937_64& rng, int kind) {
  Scene s;
  std::uniform_int_distribution<int> shift(0, 2);
  if (kind % 2 == 0) {
    s.bounds = ExactBox2{point("0", "0"), point("12", "12")};
  } else {
    Polygon l;  // an L of free space
    for (const auto& [x, y] : {std::pair{0, 0}, {12, 0}, {12, 5}, {6, 5}, {6, 12}, {0, 12}}) l.vertices.push_back({Decimal(x), Decimal(y)});
    s.enclosures.push_back(l);
  }
  const int a = 1 + shift(rng), b = 1 + shift(rng);
  Obstacle ring{"ring", {make_rectangle(Decimal(a), Decimal(b), Decimal(6), Decimal(6)), {}}};
  Polygon hole = make_rectangle(Decimal(a + 1), Decimal(b + 1), Decimal(4), Decimal(3));
  std::reverse(hole.vertices.begin(), hole.vertices.end());
  ring.shape.holes.push_back(hole);
  s.obstacles.push_back(ring);
  s.obstacles.push_back({"island", {make_rectangle(Decimal(a + 2), Decimal(b + 2), Decimal(1), Decimal(1)), {}}});
  // A square touching the ring's outer corner (a pinch) and one touching the island's corner.
  s.obstacles.push_back({"corner", {make_rectangle(Decimal(a + 6), Decimal(b + 6), Decimal(1), Decimal(1)), {}}});
  s.obstacles.push_back({"inner", {make_rectangle(Decimal(a + 3), Decimal(b + 3), Decimal(1), Decimal(1)), {}}});
  // A triangle in the gap (collinear with the ring's side).
  Polygon tri;
  tri.vertices = {{Decimal(a + 7), Decimal(b)}, {Decimal(a + 9), Decimal(b)}, {Decimal(a + 8), Decimal(b + 2)}};
  s.obstacles.push_back({"tri", {tri, {}}});
  return s;
}

// Query points: random decimals (some in obstacles), boundary vertices and edge midpoints.
std::vector<ExactPoint2> query_points(std::mt19937_64& rng, const VisibilityGraph& graph, const Box2& box, int count) {
  std::vector<ExactPoint2> points;
  std::uniform_real_distribution<double> x(box.min.x(), box.max.x()), y(box.min.y(), box.max.y());
  for (int i = 0; i < count; ++i) points.push_back({test::decimal(x(rng), 1), test::decimal(y(rng), 1)});
  const auto& v = graph.vertices();
  if (!v.empty()) {
    std::uniform_int_distribution<std::size_t> pick(0, v.size() - 1);
    for (int i = 0; i < count / 2; ++i) {
      const Point2 p = v[pick(rng)];
      points.push_back({Decimal::from_double(p.x()), Decimal::from_double(p.y())});  // exact: half-unit grids
    }
    for (int i = 0; i < count / 4 && !graph.edges().empty(); ++i) {
      std::uniform_int_distribution<std::size_t> e(0, graph.edges().size() - 1);
      const auto& [a, b] = graph.edges()[e(rng)];
      const Point2 m = (v[a] + v[b]) / 2;
      points.push_back({Decimal::from_double(m.x()), Decimal::from_double(m.y())});
    }
  }
  return points;
}

// A path the mesh's line-of-sight walk found (no search node expanded) is the straight segment,
// and the graph's shortest path is as long: the walk is right to say the segment is free.
// Returns 1 for such a path.
int check_line_of_sight(const ShortestPath& mesh, const ShortestPath& graph, const ExactPoint2& a, const ExactPoint2& b, const std::string& what) {
  if (mesh.status != PathStatus::found || mesh.settled != 0) return 0;
  if (a == b) return 0;  // answered before any walk
  EXPECT_EQ(mesh.points.size(), 2u) << what;
  EXPECT_GE(mesh.query_edges, 1u) << what;  // the triangles crossed
  EXPECT_NEAR(graph.length, std::hypot(b.x.to_double() - a.x.to_double(), b.y.to_double() - a.y.to_double()), 1e-9 * graph.length) << what;
  return 1;
}

// Every pair of a few query points, both engines (the mesh with and without the line-of-sight
// walk), one pinch model. Adds to `straight` the paths the walk found.
int compare_on(const Scene& s, Pinches pinches, std::mt19937_64& rng, int count, const std::string& what, int& straight) {
  const VisibilityGraph graph(s, {VisibilityMethod::sweep, {}, 0.0, 1, pinches});
  const NavigationMesh mesh(s, {{}, 0.0, pinches}), search_only(s, {{}, 0.0, pinches, false});
  const std::vector<ExactPoint2> points = query_points(rng, graph, extent(s), count);
  int found = 0;
  for (std::size_t i = 0; i + 1 < points.size(); i += 2) {
    const ShortestPath g = graph.shortest_path(points[i], points[i + 1]);
    const ShortestPath m = mesh.shortest_path(points[i], points[i + 1]);
    const ShortestPath o = search_only.shortest_path(points[i], points[i + 1]);
    const std::string query = what + " query " + std::to_string(i / 2) + " (" + points[i].x.to_string() + ", " + points[i].y.to_string() +
                              ") -> (" + points[i + 1].x.to_string() + ", " + points[i + 1].y.to_string() + ")\n" + format_scene(s);
    expect_same(m, g, query);
    expect_same(o, g, query + " (search only)");
    straight += check_line_of_sight(m, g, points[i], points[i + 1], query);
    if (o.status == PathStatus::found && !(points[i] == points[i + 1])) {
      EXPECT_GT(o.query_edges, 0u) << query;  // the search ran
    }
    found += g.status == PathStatus::found;
    if (::testing::Test::HasFatalFailure()) return found;
  }
  return found;
}

TEST(NavigationMesh, SameLengthsAsTheVisibilityGraphOnRandomScenes) {
  std::mt19937_64 rng(16);
  int found = 0, closed_differs = 0, straight = 0;
  const int n = test::trials(240);
  for (int trial = 0; trial < n; ++trial) {
    const Scene s = trial % 3 == 0   ? test::random_scene(rng, trial / 3)
                    : trial % 3 == 1 ? random_grid_scene(rng, 6 + trial % 7, 5 + trial % 5, 0.3 + 0.05 * (trial % 4))
                                     : holes_scene(rng, trial);
    for (const Pinches pinches : {Pinches::open, Pinches::closed}) {
      found += compare_on(s, pinches, rng, 16, "trial " + std::to_string(trial) + " pinches " + to_string(pinches), straight);
      if (HasFatalFailure()) return;
    }
    // The two models differ somewhere (grids have pinches): the same query, both models.
    if (trial % 3 == 1) {
      const NavigationMesh open(s, {{}, 0.0, Pinches::open}), closed(s, {{}, 0.0, Pinches::closed});
      std::uniform_real_distribution<double> x(0.0, 12.0);
      for (int q = 0; q < 10; ++q) {
        const ExactPoint2 a{test::decimal(x(rng), 1), test::decimal(x(rng), 1)}, b{test::decimal(x(rng), 1), test::decimal(x(rng), 1)};
        const ShortestPath po = open.shortest_path(a, b), pc = closed.shortest_path(a, b);
        if (po.status != PathStatus::found) continue;
        // Closing pinches removes paths: never shorter, sometimes none.
        if (pc.status == PathStatus::found) {
          EXPECT_GE(pc.length, po.length - 1e-9) << trial;
        }
        closed_differs += pc.status != PathStatus::found || pc.length > po.length + 1e-9;
      }
    }
  }
  EXPECT_GT(found, 15 * n);
  EXPECT_GT(closed_differs, n / 16);
  // The walk answers a good share of the queries, and not all of them (many need a bend).
  EXPECT_GT(straight, 3 * n);
  EXPECT_LT(straight, found);
}

TEST(NavigationMesh, ClosedPinchGraphSweepAgreesWithTheNaiveOracle) {
  std::mt19937_64 rng(61);
  const int n = test::trials(120);
  for (int trial = 0; trial < n; ++trial) {
    const Scene s = trial % 2 ? random_grid_scene(rng, 7, 6, 0.35) : test::random_scene(rng, trial / 2);
    const VisibilityGraph naive(s, {VisibilityMethod::naive, {}, 0.0, 1, Pinches::closed});
    const VisibilityGraph sweep(s, {VisibilityMethod::sweep, {}, 0.0, 1, Pinches::closed});
    ASSERT_EQ(naive.vertex_count(), sweep.vertex_count()) << trial;
    EXPECT_EQ(naive.edges(), sweep.edges()) << trial << "\n" << format_scene(s);
    // Closed pinches only remove edges (and split pinch vertices): never more edges.
    const VisibilityGraph open(s, {VisibilityMethod::sweep, {}, 0.0, 1, Pinches::open});
    EXPECT_LE(sweep.edge_count(), open.edge_count()) << trial;
  }
}

TEST(NavigationMesh, TouchingSquaresPassOnlyWhenPinchesAreOpen) {
  // Two unit squares meeting at (2, 2); from the north-west sector to the south-east one.
  Scene s;
  s.bounds = ExactBox2{point("0", "0"), point("4", "4")};
  s.obstacles.push_back({"A", {make_rectangle(Decimal(1), Decimal(1), Decimal(1), Decimal(1)), {}}});
  s.obstacles.push_back({"B", {make_rectangle(Decimal(2), Decimal(2), Decimal(1), Decimal(1)), {}}});
  const ExactPoint2 a = point("1.5", "2.5"), b = point("2.5", "1.5");
  for (const bool mesh : {true, false}) {
    auto length = [&](Pinches p) {
      const ShortestPath path = mesh ? NavigationMesh(s, {{}, 0.0, p}).shortest_path(a, b)
                                     : VisibilityGraph(s, {VisibilityMethod::sweep, {}, 0.0, 1, p}).shortest_path(a, b);
      EXPECT_EQ(path.status, PathStatus::found);
      return path.length;
    };
    EXPECT_DOUBLE_EQ(length(Pinches::open), std::sqrt(2.0)) << mesh;           // straight through (2, 2)
    EXPECT_DOUBLE_EQ(length(Pinches::closed), 2.0 + std::sqrt(2.0)) << mesh;   // round A (or B)
  }
  // A start at the pinch itself leaves into either sector, in both models.
  for (const Pinches p : {Pinches::open, Pinches::closed}) {
    const NavigationMesh m(s, {{}, 0.0, p});
    const ShortestPath from_pinch = m.shortest_path(point("2", "2"), b);
    ASSERT_EQ(from_pinch.status, PathStatus::found);
    EXPECT_DOUBLE_EQ(from_pinch.length, std::sqrt(0.5));
  }
}

TEST(NavigationMesh, LineOfSightWalkAnswersOnlyClearSegments) {
  // One rectangle A = [3, 4] x [3, 7] in [0, 10]^2.
  Scene s;
  s.bounds = ExactBox2{point("0", "0"), point("10", "10")};
  s.obstacles.push_back({"A", {make_rectangle(Decimal(3), Decimal(3), Decimal(1), Decimal(4)), {}}});
  for (const Pinches p : {Pinches::open, Pinches::closed}) {
    const NavigationMesh mesh(s, {{}, 0.0, p});
    // Clear: the walk answers (no node expanded, the triangles crossed counted).
    const ShortestPath clear = mesh.shortest_path(point("1", "1"), point("9", "1"));
    EXPECT_EQ(clear.length, 8.0);
    EXPECT_EQ(clear.settled, 0u);
    EXPECT_GE(clear.query_edges, 2u);
    // The goal at A's corner, on the start's own triangle edge: still the walk's.
    const ShortestPath to_corner = mesh.shortest_path(point("1", "1"), point("3", "3"));
    EXPECT_DOUBLE_EQ(to_corner.length, std::sqrt(8.0));
    EXPECT_EQ(to_corner.settled, 0u);
    // Blocked by A: the search, round it.
    const ShortestPath round = mesh.shortest_path(point("1", "5"), point("9", "5"));
    EXPECT_GT(round.settled, 0u);
    EXPECT_DOUBLE_EQ(round.length, std::sqrt(8.0) + 1.0 + std::sqrt(29.0));  // by (3, 7) and (4, 7), or below
    // Grazing A's corner (3, 3) from outside: free, but the line meets a vertex, so the walk
    // leaves it to the search, which finds the straight segment.
    const ShortestPath graze = mesh.shortest_path(point("1", "4"), point("5", "2"));
    EXPECT_GT(graze.settled, 0u);
    EXPECT_DOUBLE_EQ(graze.length, std::sqrt(20.0));
    ASSERT_EQ(graze.points.size(), 2u);
    // From a point on A's boundary edge, into A: blocked at once; away from it: the walk.
    const ShortestPath into = mesh.shortest_path(point("3", "5"), point("5", "5"));
    EXPECT_GT(into.settled, 0u);
    EXPECT_GT(into.length, 2.0);
    const ShortestPath away = mesh.shortest_path(point("3", "5"), point("1", "5"));
    EXPECT_EQ(away.settled, 0u);
    EXPECT_EQ(away.length, 2.0);
  }
}

TEST(NavigationMesh, ShippedWorldsGiveTheGraphsLengths) {
  std::mt19937_64 rng(3);
  int worlds = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kData)) {
    const std::string path = entry.path().string();
    const std::string ext = entry.path().extension().string();
    if (ext != ".scene" && ext != ".poly" && ext != ".wkt") continue;
    const Scene s = read_scene_file(path, std::nullopt, ReadOptions{false, false});
    if (s.chain) continue;
    ++worlds;
    for (const Pinches pinches : {Pinches::open, Pinches::closed}) {
      // A point, and the scene's robot (or a small box) at two headings.
      std::vector<std::optional<Polygon>> robots{std::nullopt, make_rectangle(Decimal::parse("-0.2"), Decimal::parse("-0.1"), Decimal::parse("0.4"), Decimal::parse("0.2"))};
      if (s.robot && !s.robot->is_point()) robots.push_back(s.robot->shape);
      for (const auto& robot : robots) {
        for (const double theta : {0.0, 30.0}) {
          if (!robot && theta != 0.0) continue;
          const VisibilityGraph graph(s, {VisibilityMethod::sweep, robot, theta, 1, pinches});
          const NavigationMesh mesh(s, {robot, theta, pinches}), search_only(s, {robot, theta, pinches, false});
          const std::string what = path + " pinches " + to_string(pinches) + (robot ? " robot at " + std::to_string(theta) : " point");
          if (s.start && s.goal) {
            const ShortestPath g = graph.shortest_path(s.start->position, s.goal->position);
            expect_same(mesh.shortest_path(s.start->position, s.goal->position), g, what);
            expect_same(search_only.shortest_path(s.start->position, s.goal->position), g, what + " (search only)");
          }
          const Box2 box = extent(s);
          std::uniform_real_distribution<double> x(box.min.x(), box.max.x()), y(box.min.y(), box.max.y());
          for (int q = 0; q < 12; ++q) {
            const ExactPoint2 a{test::decimal(x(rng), 2), test::decimal(y(rng), 2)}, b{test::decimal(x(rng), 2), test::decimal(y(rng), 2)};
            const ShortestPath g = graph.shortest_path(a, b);
            expect_same(mesh.shortest_path(a, b), g, what + " query " + std::to_string(q));
            expect_same(search_only.shortest_path(a, b), g, what + " query " + std::to_string(q) + " (search only)");
            if (HasFatalFailure()) return;
          }
        }
      }
    }
  }
  EXPECT_GE(worlds, 9);
}

TEST(NavigationMesh, MovingAiArenaScenariosAgreeWithTheGraph) {
  // The Dragon Age arena as a polygon map; every scenario's cells, centre to centre.
  const GridMap grid = GridMap::read(kTestData + "/movingai/arena.map");
  const Scene s = polygon_map(grid);
  const std::vector<Scenario> scenarios = parse_scenarios(read_text_file(kTestData + "/movingai/arena.map.scen"));
  ASSERT_GT(scenarios.size(), 100u);
  int same_path = 0, straight = 0;
  for (const Pinches pinches : {Pinches::open, Pinches::closed}) {
    const VisibilityGraph graph(s, {VisibilityMethod::sweep, {}, 0.0, 0, pinches});
    const NavigationMesh mesh(s, {{}, 0.0, pinches}), search_only(s, {{}, 0.0, pinches, false});
    for (const Scenario& sc : scenarios) {
      const ExactPoint2 a = cell_centre(grid, sc.start), b = cell_centre(grid, sc.goal);
      const ShortestPath g = graph.shortest_path(a, b), m = mesh.shortest_path(a, b);
      const std::string what = "scenario " + a.x.to_string() + " " + a.y.to_string() + " -> " + b.x.to_string() + " " + b.y.to_string();
      expect_same(m, g, what);
      expect_same(search_only.shortest_path(a, b), g, what + " (search only)");
      straight += check_line_of_sight(m, g, a, b, what);
      EXPECT_EQ(g.status, PathStatus::found);
      // The same path: the same double exactly (the mesh rounds half-integer paths in
      // double-double arithmetic, the graph always with MPFR).
      if (m.points == g.points) {
        EXPECT_EQ(m.length, g.length);
        ++same_path;
      }
      // Any-angle paths are never longer than the octile ones (which also avoid corner cuts).
      if (g.status == PathStatus::found) {
        EXPECT_LE(m.length, sc.optimal + 1e-4);
      }
      if (HasFatalFailure()) return;
    }
  }
  EXPECT_GT(same_path, 200);
  EXPECT_GT(straight, 100);  // of 320 (160 a model): the arena is open
}

TEST(NavigationMesh, RegressionsFromTheAdversarialReview) {
  const std::string dir = kTestData + "/mesh/";
  struct Case {
    const char* scene;
    const char* sx;
    const char* sy;
    const char* gx;
    const char* gy;
    bool box;  // a 1 x 0.2 box at 30 degrees
  };
  const Case cases[] = {
      {"spike.scene", "5", "5.99999999999999999", "3", "2.5", false},
      {"far-and-fine-rects.scene", "1000000000.000005", "1000000000.000006", "1000000000", "1000000000.000003", false},
      {"squares-5x5.scene", "3.48301270189227718532265498652122914791107177734375",
       "3.16339745962138518819983801222406327724456787109375", "1.5", "1", true},
      {"offset-rect.scene", "1007", "1006.5", "1000.7", "1002", false},
      {"notch.scene", "0.5100000000000000088817841970012523233890533447265625", "0.40000000000000002220446049250313080847263336181640625",
       "0.4", "0.3", false},
      {"tiny.scene", "0", "2e-201", "8e-201", "5e-201", false},
      {"far-and-tiny.scene", "1000000000", "1000000000.000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000002",
       "1000000000.000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000008", "1000000000.000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000005", false},
  };
  for (const Case& c : cases) {
    const Scene s = read_scene_file(dir + c.scene, std::nullopt, ReadOptions{false, false});
    std::optional<Polygon> robot;
    if (c.box) robot = make_rectangle(Decimal::parse("-0.5"), Decimal::parse("-0.1"), Decimal(1), Decimal::parse("0.2"));
    const ExactPoint2 a{Decimal::parse(c.sx), Decimal::parse(c.sy)}, b{Decimal::parse(c.gx), Decimal::parse(c.gy)};
    for (const Pinches p : {Pinches::open, Pinches::closed}) {
      const VisibilityGraph graph(s, {VisibilityMethod::sweep, robot, c.box ? 30.0 : 0.0, 1, p});
      for (const bool line_of_sight : {true, false}) {
        const NavigationMesh mesh(s, {robot, c.box ? 30.0 : 0.0, p, line_of_sight});
        const ShortestPath g = graph.shortest_path(a, b);
        ASSERT_EQ(g.status, PathStatus::found) << c.scene;
        expect_same(mesh.shortest_path(a, b), g, c.scene);
        expect_same(mesh.shortest_path(b, a), graph.shortest_path(b, a), std::string(c.scene) + " backwards");
      }
    }
  }
}

TEST(NavigationMesh, PointsOutsideTheFreeRegionGetTheGraphsStatuses) {
  const Scene s = read_scene_file(kData + "/env1.scene");
  const NavigationMesh mesh(s);
  const VisibilityGraph graph(s);
  for (const auto& [a, b] : {std::pair{point("3.5", "5"), point("9", "9")}, {point("1", "1"), point("7", "6")},
                             {point("-1", "1"), point("9", "9")}, {point("1", "1"), point("11", "5")}}) {
    const ShortestPath m = mesh.shortest_path(a, b), g = graph.shortest_path(a, b);
    EXPECT_NE(m.status, PathStatus::found);
    EXPECT_EQ(m.status, g.status);
    EXPECT_EQ(m.reason, g.reason);
    EXPECT_EQ(m.obstacle, g.obstacle);
  }
  // A ring around the goal: no path.
  Scene ring;
  ring.bounds = ExactBox2{point("0", "0"), point("10", "10")};
  Obstacle o{"ring", {make_rectangle(Decimal(2), Decimal(2), Decimal(6), Decimal(6)), {}}};
  Polygon hole = make_rectangle(Decimal(3), Decimal(3), Decimal(4), Decimal(4));
  std::reverse(hole.vertices.begin(), hole.vertices.end());
  o.shape.holes.push_back(hole);
  ring.obstacles.push_back(o);
  const ShortestPath none = NavigationMesh(ring).shortest_path(point("1", "1"), point("5", "5"));
  EXPECT_EQ(none.status, PathStatus::no_path);
  // A robot wider than the bounds: no free space at all.
  const NavigationMesh empty(s, {make_rectangle(Decimal(-6), Decimal(-6), Decimal(12), Decimal(12)), 0.0, Pinches::open});
  EXPECT_EQ(empty.triangle_count(), 0u);
  EXPECT_NE(empty.shortest_path(point("5", "5"), point("6", "6")).status, PathStatus::found);
}

TEST(NavigationMesh, QueriesRunConcurrentlyOnOneMesh) {
  std::mt19937_64 rng(9);
  const Scene s = random_grid_scene(rng, 40, 40, 0.3);
  const NavigationMesh mesh(s, {{}, 0.0, Pinches::closed});
  std::uniform_real_distribution<double> x(0.0, 40.0);
  std::vector<std::pair<ExactPoint2, ExactPoint2>> queries;
  for (int i = 0; i < 200; ++i) queries.push_back({{test::decimal(x(rng), 1), test::decimal(x(rng), 1)}, {test::decimal(x(rng), 1), test::decimal(x(rng), 1)}});
  std::vector<ShortestPath> alone;
  for (const auto& [a, b] : queries) alone.push_back(mesh.shortest_path(a, b));
  std::vector<std::vector<ShortestPath>> together(3);
  std::vector<std::thread> threads;
  for (auto& out : together) {
    threads.emplace_back([&] {
      for (const auto& [a, b] : queries) out.push_back(mesh.shortest_path(a, b));
    });
  }
  for (auto& t : threads) t.join();
  int found = 0;
  for (const auto& out : together) {
    ASSERT_EQ(out.size(), alone.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
      EXPECT_EQ(out[i].status, alone[i].status);
      EXPECT_EQ(out[i].length, alone[i].length);
      found += out[i].status == PathStatus::found;
    }
  }
  EXPECT_GT(found, 300);
}

}  // namespace
}  // namespace cspace
