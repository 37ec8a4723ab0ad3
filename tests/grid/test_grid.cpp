// SPDX-License-Identifier: MIT
#include <cspace/error.hpp>
#include <cspace/grid.hpp>
#include <cspace/region.hpp>
#include <cspace/scene_io.hpp>

#include "cspace/random_polygons.hpp"
#include "trials.hpp"

#include <gtest/gtest.h>

#include <memory>

#include <cmath>
#include <random>

namespace cspace {
namespace {

const std::string kMovingAi = std::string(CSPACE_TEST_DATA_DIR) + "/movingai";

GridMap random_map(std::mt19937_64& rng, int w, int h, double density) {
  GridMap map(w, h);
  std::bernoulli_distribution blocked(density);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (blocked(rng)) map.set_blocked(x, y, true);
    }
  }
  return map;
}

TEST(GridMap, ReadsMovingAiAndAscii) {
  const GridMap arena = GridMap::read(kMovingAi + "/arena.map");
  EXPECT_EQ(arena.width(), 49);
  EXPECT_EQ(arena.height(), 49);
  EXPECT_FALSE(arena.free(0, 0));
  EXPECT_TRUE(arena.free(3, 1));
  EXPECT_EQ(GridMap::parse_movingai(arena.to_movingai()).to_ascii(), arena.to_ascii());
  const GridMap ascii = GridMap::parse_ascii("..#\r\n.G@\n");
  EXPECT_EQ(ascii.width(), 3);
  EXPECT_FALSE(ascii.free(2, 0));
  EXPECT_TRUE(ascii.free(1, 1));
  EXPECT_FALSE(ascii.free(3, 0));  // outside
}

TEST(GridMap, BadMapsGetTheirOwnMessages) {
  const struct {
    const char* text;
    std::size_t line, column;
    const char* message;
  } cases[] = {
      {"type tile\nheight 1\nwidth 1\nmap\n.\n", 1, 1, "expected the MovingAI header"},
      {"type octile\nheight x\nwidth 1\nmap\n.\n", 2, 7, "'height' needs a positive whole number"},
      {"type octile\nheight 2\nwidth 3\nmap\n...\n..\n", 6, 3, "row 1 has 2 cells; the map is 3 wide"},
      {"type octile\nheight 1\nwidth 3\nmap\n.X.\n", 5, 2, "unknown cell character 'X'"},
      {"type octile\nheight 3\nwidth 1\nmap\n.\n.\n", 6, 1, "the map has 2 rows; its header says 3"},
      {"type octile\nheight 1\nwidth 1\n", 3, 1, "the MovingAI header is cut short"},
  };
  for (const auto& c : cases) {
    try {
      GridMap::parse_movingai(c.text, "m.map");
      ADD_FAILURE() << c.text;
    } catch (const ParseError& e) {
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_EQ(e.column(), c.column) << e.what();
      EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(GridMap::parse_ascii("..\n.\n"), ParseError);
  EXPECT_THROW(GridMap::parse_ascii(""), ParseError);
}

TEST(GridMap, RasterizesExactly) {
  // A rectangle exactly on cell lines blocks only the cells it covers, not the neighbours it
  // touches; one a hair wider also blocks the next column.
  const Scene s = parse_scene("bounds 0 0 4 2\nrect A 1 0 1 1\n");
  const GridMap g = GridMap::rasterize(s, Decimal(1));
  EXPECT_EQ(g.width(), 4);
  EXPECT_EQ(g.height(), 2);
  EXPECT_EQ(g.to_ascii(), "....\n.@..\n");
  const GridMap wider = GridMap::rasterize(parse_scene("bounds 0 0 4 2\nrect A 1 0 1.0000001 1\n"), Decimal(1));
  EXPECT_EQ(wider.to_ascii(), "....\n.@@.\n");
  // Decimal cell sizes stay exact: 0.1-wide cells over [0, 0.3] are 3, not 4.
  EXPECT_EQ(GridMap::rasterize(parse_scene("bounds 0 0 0.3 0.1\n"), Decimal::parse("0.1")).width(), 3);
  EXPECT_THROW(GridMap::rasterize(parse_scene("rect A 0 0 1 1\n"), Decimal(1)), InvalidArgument);
}

// The oracle: one exact polygon test per cell (what rasterize did before its scanline version).
GridMap rasterize_per_cell(const Scene& scene, const Decimal& cell_size, int w, int h) {
  GridMap map(w, h);
  const ExactBox2& b = *scene.bounds;
  for (const Obstacle& o : scene.obstacles) {
    const Region obstacle(o.shape);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const ExactBox2 cell{{b.min.x + Decimal(x) * cell_size, b.max.y - Decimal(y + 1) * cell_size},
                             {b.min.x + Decimal(x + 1) * cell_size, b.max.y - Decimal(y) * cell_size}};
        if (relate(Region::box(cell), obstacle).contact == Contact::overlapping) map.set_blocked(x, y, true);
      }
    }
  }
  return map;
}

TEST(GridMap, RasterizeMatchesPerCellOracle) {
  // Coordinates on a 0.1 or 0.5 lattice and cell sizes 0.5 and 1 put edges along grid lines,
  // vertices on grid corners and cell centres, and boundaries through centres: the cases the
  // scanline has to decide exactly. Obstacles may overlap and have holes; some reach past the
  // bounds.
  std::mt19937_64 rng(2024);
  std::uniform_int_distribution<int> half_units(-2, 17);
  int blocked_cells = 0;
  for (int trial = 0, n = test::trials(150); trial < n; ++trial) {
    Scene scene;
    scene.bounds = ExactBox2{{Decimal(0), Decimal(0)}, {Decimal(8), Decimal(6)}};
    const Decimal cell = trial % 3 == 0 ? Decimal(1) : (trial % 3 == 1 ? Decimal::parse("0.5") : Decimal::parse("0.7"));
    for (int k = 0; k < 2; ++k) {
      std::uniform_real_distribution<double> at(0.5, 7.5);
      Polygon star = test::random_star(rng, at(rng), at(rng) * 0.75, 7, 0.4, 2.0);
      for (ExactPoint2& v : star.vertices) v = {test::decimal(v.x.to_double(), 1), test::decimal(v.y.to_double(), 1)};
      if (!find_defect(star)) scene.obstacles.push_back({"S" + std::to_string(k), {star, {}}});
    }
    auto half = [&] { return Decimal(half_units(rng)) * Decimal::parse("0.5"); };
    const Decimal x = half(), y = half();
    const Decimal w = Decimal(1 + trial % 4), h = Decimal(1 + trial % 3);
    PolygonWithHoles framed{make_rectangle(x, y, w + Decimal(1), h + Decimal(1)), {}};
    if (trial % 2 == 0) framed.holes.push_back(make_rectangle(x + Decimal::parse("0.5"), y + Decimal::parse("0.5"), w, h));
    scene.obstacles.push_back({"R", framed});
    const GridMap fast = GridMap::rasterize(scene, cell);
    const GridMap slow = rasterize_per_cell(scene, cell, fast.width(), fast.height());
    ASSERT_EQ(fast.to_ascii(), slow.to_ascii()) << "trial " << trial << "\n" << format_scene(scene);
    for (int yy = 0; yy < fast.height(); ++yy) {
      for (int xx = 0; xx < fast.width(); ++xx) blocked_cells += !fast.free(xx, yy);
    }
  }
  EXPECT_GT(blocked_cells, 1000);  // the scenes are not trivially empty
}

TEST(Heuristic, ParsesNamesAndEvaluates) {
  EXPECT_DOUBLE_EQ(Heuristic::parse("manhattan")(3, -4), 7);
  EXPECT_DOUBLE_EQ(Heuristic::parse("chebyshev")(3, -4), 4);
  EXPECT_DOUBLE_EQ(Heuristic::parse("octile")(3, 4), 4 + (std::sqrt(2.0) - 1) * 3);
  EXPECT_DOUBLE_EQ(Heuristic::parse("euclidean")(3, 4), 5);
  EXPECT_DOUBLE_EQ(Heuristic::parse("euclidean/2")(3, 4), 2.5);
  EXPECT_DOUBLE_EQ(Heuristic::parse("max(chebyshev, manhattan/2)")(1, 9), 9);
  EXPECT_EQ(Heuristic::parse("max(octile,euclidean/1.5)").name(), "max(octile,euclidean/1.5)");
  for (const char* bad : {"", "taxicab", "max(octile)", "euclidean/0", "euclidean/-1", "max(a,b", "octile extra"}) {
    EXPECT_THROW(Heuristic::parse(bad), InvalidArgument) << bad;
  }
}

TEST(GridSearch, ArenaScenariosAllMatchTheirOptimalLengths) {
  const GridMap map = GridMap::read(kMovingAi + "/arena.map");
  const auto scenarios = parse_scenarios(read_text_file(kMovingAi + "/arena.map.scen"));
  ASSERT_EQ(scenarios.size(), 160u);
  check_scenarios(scenarios, map, "arena.map.scen", "arena.map");
  GridSearch engine(map, GridMoves{8, true, false});
  const std::size_t memory = engine.memory_bytes();
  for (const char* h : {"octile", "zero", "euclidean", "max(octile,chebyshev)"}) {
    for (const Scenario& s : scenarios) {
      const GridPath p = engine.search(s.start, s.goal, Heuristic::parse(h));
      ASSERT_EQ(p.status, PathStatus::found);
      EXPECT_NEAR(p.cost, s.optimal, 1e-4) << h << " line " << s.line;
    }
  }
  EXPECT_EQ(engine.memory_bytes(), memory);  // 640 searches, no growth
}

TEST(GridSearch, AStarMatchesDijkstraOnRandomMapsForEveryMoveModel) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 60; ++trial) {
    const GridMap map = random_map(rng, 30, 20, 0.3);
    std::uniform_int_distribution<int> x(0, 29), y(0, 19);
    for (const GridMoves moves : {GridMoves{4, false, false}, GridMoves{8, false, false}, GridMoves{8, true, false},
                                  GridMoves{8, true, true}}) {
      GridSearch engine(map, moves);
      const Cell a{x(rng), y(rng)}, b{x(rng), y(rng)};
      if (!map.free(a.x, a.y) || !map.free(b.x, b.y)) continue;
      const std::vector<double> hstar = cost_to_go(map, moves, b);
      const GridPath dijkstra = engine.search(a, b, Heuristic::parse("zero"));
      const char* h = moves.connectivity == 4 ? "manhattan" : (moves.octile ? "octile" : "chebyshev");
      const GridPath astar = engine.search(a, b, Heuristic::parse(h));
      const GridPath weighted = engine.search(a, b, Heuristic::parse(h), 2.0);
      ASSERT_EQ(dijkstra.status, astar.status);
      const double truth = hstar[static_cast<std::size_t>(a.y) * map.width() + a.x];
      if (dijkstra.status == PathStatus::no_path) {
        EXPECT_TRUE(std::isinf(truth));
        continue;
      }
      EXPECT_NEAR(dijkstra.cost, truth, 1e-9);
      EXPECT_NEAR(astar.cost, truth, 1e-9);
      EXPECT_LE(astar.expansions, dijkstra.expansions);
      EXPECT_LE(weighted.cost, 2.0 * truth + 1e-9);
      // The path is a chain of allowed moves whose costs add up.
      double cost = 0;
      for (std::size_t i = 1; i < astar.cells.size(); ++i) {
        const int dx = std::abs(astar.cells[i].x - astar.cells[i - 1].x), dy = std::abs(astar.cells[i].y - astar.cells[i - 1].y);
        ASSERT_LE(dx, 1);
        ASSERT_LE(dy, 1);
        ASSERT_TRUE(map.free(astar.cells[i].x, astar.cells[i].y));
        if (dx && dy && !moves.corner_cutting) {
          ASSERT_TRUE(map.free(astar.cells[i - 1].x + (astar.cells[i].x - astar.cells[i - 1].x), astar.cells[i - 1].y));
          ASSERT_TRUE(map.free(astar.cells[i - 1].x, astar.cells[i - 1].y + (astar.cells[i].y - astar.cells[i - 1].y)));
        }
        if (moves.connectivity == 4) {
          ASSERT_EQ(dx + dy, 1);
        }
        cost += dx && dy && moves.octile ? std::sqrt(2.0) : 1.0;
      }
      EXPECT_NEAR(cost, astar.cost, 1e-9);
    }
  }
}

TEST(GridSearch, CornerCuttingRule) {
  // .@
  // ..   A diagonal from (0,0) to (1,1) passes the blocked (1,0): allowed only with cutting.
  const GridMap map = GridMap::parse_ascii(".@\n..\n");
  GridSearch strict(map, GridMoves{8, true, false}), cutting(map, GridMoves{8, true, true});
  EXPECT_DOUBLE_EQ(strict.search({0, 0}, {1, 1}, Heuristic::parse("octile")).cost, 2.0);
  EXPECT_DOUBLE_EQ(cutting.search({0, 0}, {1, 1}, Heuristic::parse("octile")).cost, std::sqrt(2.0));
  const GridPath blocked = strict.search({1, 0}, {1, 1}, Heuristic::parse("octile"));
  EXPECT_EQ(blocked.status, PathStatus::start_blocked);
  EXPECT_EQ(blocked.reason, "start (1, 0) is blocked");
  const GridPath outside = strict.search({0, 0}, {5, 1}, Heuristic::parse("octile"));
  EXPECT_EQ(outside.status, PathStatus::goal_outside);
  EXPECT_EQ(outside.reason, "goal (5, 1) is outside the 2 x 2 grid");
  EXPECT_THROW(strict.search({0, 0}, {1, 1}, Heuristic::parse("octile"), 0.5), InvalidArgument);
}

TEST(GridSearch, TheEngineOutlivesItsMap) {
  // The engine copies the cells: the map may go away (or change) after it is built.
  auto map = std::make_unique<GridMap>(GridMap::parse_ascii("...\n.@.\n...\n"));
  GridSearch engine(*map, GridMoves{8, true, false});
  map.reset();
  const GridPath p = engine.search({0, 0}, {2, 2}, Heuristic::parse("octile"));
  ASSERT_EQ(p.status, PathStatus::found);
  EXPECT_DOUBLE_EQ(p.cost, 4.0);  // round the blocked centre (no diagonal may pass it)
  EXPECT_TRUE(engine.expanded(0, 0));
  EXPECT_FALSE(engine.expanded(7, 7));
}

// The audit facts of the write-up, on an empty grid and on the arena map.
TEST(HeuristicAudit, WriteUpFactsHoldOnEmptyGridAndArena) {
  const GridMap empty(12, 12);
  const GridMap arena = GridMap::read(kMovingAi + "/arena.map");
  const GridMoves uniform8{8, false, false}, octile8{8, true, false};
  for (const auto& [map_ptr, goal_cell] : {std::pair{&empty, Cell{5, 7}}, std::pair{&arena, Cell{24, 24}}}) {
    const GridMap* map = map_ptr;
    const Cell goal = goal_cell;
    auto check = [&](const char* h, const GridMoves& moves) { return audit(*map, moves, goal, Heuristic::parse(h)); };
    const HeuristicAudit cheb = check("chebyshev", uniform8);
    EXPECT_TRUE(cheb.admissible && cheb.consistent);
    EXPECT_FALSE(check("euclidean", uniform8).admissible);
    EXPECT_TRUE(check("euclidean", octile8).admissible);
    EXPECT_TRUE(check("euclidean", octile8).consistent);
    EXPECT_FALSE(check("manhattan", uniform8).admissible);
    EXPECT_FALSE(check("manhattan", octile8).admissible);
    EXPECT_TRUE(check("manhattan/2", uniform8).admissible);
    const HeuristicAudit both = check("max(chebyshev,manhattan/2)", uniform8);
    EXPECT_TRUE(both.admissible && both.consistent);
    EXPECT_TRUE(check("max(octile,euclidean)", octile8).consistent);
    EXPECT_GT(cheb.reachable, 100u);
  }
  // The write-up's example: from (2,3) to (5,7) with uniform 8-connected moves, h* = 4 but the
  // Euclidean distance is 5.
  const std::vector<double> hstar = cost_to_go(empty, uniform8, {5, 7});
  EXPECT_DOUBLE_EQ(hstar[3 * 12 + 2], 4.0);
  EXPECT_DOUBLE_EQ(Heuristic::parse("euclidean")(2 - 5, 3 - 7), 5.0);
  const HeuristicAudit e = audit(empty, uniform8, {5, 7}, Heuristic::parse("euclidean"));
  EXPECT_GT(e.worst_h, e.worst_hstar);
  EXPECT_GT(e.inadmissible, 0u);
}

// Inconsistent heuristics, with their worst move worked out by hand, so an audit that always
// answered "consistent" fails here. On an empty 5 x 4 grid with the goal at (2, 1) and uniform
// 8-connected moves (every move costs 1), a diagonal step towards the goal lowers Manhattan by 2
// and octile by 1 + (sqrt 2 - 1) = sqrt 2, so h(n) - c - h(n') is 1 (Manhattan) or sqrt 2 - 1
// (octile) on exactly those steps: one from each cell off the goal's row and column,
// (5 - 1)(4 - 1) = 12 moves. Sideways and straight steps never break consistency.
TEST(HeuristicAudit, InconsistentHeuristicsAndTheirWorstMoves) {
  const GridMap empty(5, 4);
  const GridMoves uniform8{8, false, false};
  const Cell goal{2, 1};
  for (const auto& [name, excess] : {std::pair{"manhattan", 1.0}, std::pair{"octile", std::sqrt(2.0) - 1}}) {
    const HeuristicAudit a = audit(empty, uniform8, goal, Heuristic::parse(name));
    EXPECT_FALSE(a.consistent) << name;
    EXPECT_EQ(a.inconsistent, 12u) << name;
    EXPECT_NEAR(a.worst_excess, excess, 1e-12) << name;
    // The worst move is a diagonal step that brings both coordinates one closer to the goal.
    const int dx = a.worst_to.x - a.worst_from.x, dy = a.worst_to.y - a.worst_from.y;
    EXPECT_EQ(std::abs(dx), 1) << name;
    EXPECT_EQ(std::abs(dy), 1) << name;
    EXPECT_EQ(std::abs(a.worst_to.x - goal.x), std::abs(a.worst_from.x - goal.x) - 1) << name;
    EXPECT_EQ(std::abs(a.worst_to.y - goal.y), std::abs(a.worst_from.y - goal.y) - 1) << name;
    // Both are also inadmissible there: h(0, 0) = 2 + 1 = 3 (Manhattan), 2 + 0.414 (octile), h* = 2.
    EXPECT_FALSE(a.admissible) << name;
  }
  // Chebyshev under the same costs is consistent: each move changes it by at most 1 = c.
  const HeuristicAudit cheb = audit(empty, uniform8, goal, Heuristic::parse("chebyshev"));
  EXPECT_TRUE(cheb.consistent);
  EXPECT_EQ(cheb.inconsistent, 0u);
  EXPECT_NEAR(cheb.worst_excess, 0.0, 1e-12);  // straight steps towards the goal: 1 - 1 - 0
}

TEST(Scenarios, BadScenarioFiles) {
  EXPECT_THROW(parse_scenarios("version 1\n0 m.map 10 10 1 1 2\n"), ParseError);
  EXPECT_THROW(parse_scenarios("verzion 1\n"), ParseError);
  EXPECT_THROW(parse_scenarios("version 1\n0 m.map 10 10 1 1 12 2 3.5\n"), ParseError);  // goal outside
  const auto s = parse_scenarios("version 1\n0 m.map 10 12 1 1 2 2 1.41421\n");
  try {
    check_scenarios(s, GridMap(12, 10), "x.scen", "m.map");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("x.scen:2:1: error: the scenario names a 10 x 12 map, but m.map is 12 x 10"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace cspace

namespace cspace {
namespace {

TEST(PolygonMap, RectanglesCoverExactlyTheBlockedCells) {
  std::mt19937_64 rng(23);
  std::bernoulli_distribution blocked(0.4);
  GridMap grid(13, 9);
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) grid.set_blocked(x, y, blocked(rng));
  }
  const Scene s = polygon_map(grid);
  ASSERT_TRUE(s.bounds);
  EXPECT_EQ(s.bounds->max.x, Decimal(13));
  EXPECT_EQ(s.bounds->max.y, Decimal(9));
  // Every cell centre is inside an obstacle exactly when the cell is blocked, and the
  // rectangles' areas add up to the blocked cells (no cell twice).
  Decimal area(0);
  for (const Obstacle& o : s.obstacles) area = area + twice_signed_area(o.shape.outer);
  int count = 0;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const PlacementProblem p = check_placement(s, cell_centre(grid, {x, y}));
      EXPECT_EQ(p == PlacementProblem::inside_obstacle, !grid.free(x, y)) << x << " " << y;
      count += !grid.free(x, y);
    }
  }
  EXPECT_TRUE(area == Decimal(2 * count) || area == Decimal(-2 * count)) << area.to_string();
}

}  // namespace
}  // namespace cspace
