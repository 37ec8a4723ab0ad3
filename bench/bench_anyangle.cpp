// SPDX-License-Identifier: MIT
// Any-angle shortest paths on game maps: the navigation mesh (Polyanya on the constrained
// Delaunay triangulation) against the visibility graph. Per map: preparation (everything before
// the first query) and the per-query median over the map's queries. Maps: the shipped MovingAI
// maps as polygon maps (the typical family: Dragon Age's arena, den520d and brc202d with their
// scenarios, cell centre to cell centre), a generated map of more than 30,000 polygon vertices,
// and the mesh search's worst cases: queries whose goal is sealed off (the search exhausts the
// start's whole component), a square spiral (the one path winds through every corridor) and
// pillars behind a wall (the line-of-sight walk crosses the map before the search starts; open
// space among many small obstacles is also where the interval search generates the most).
#include <cspace/grid.hpp>
#include <cspace/navigation_mesh.hpp>
#include <cspace/scene_io.hpp>
#include <cspace/visibility_graph.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace {

using namespace cspace;

const std::string kMovingAi = CSPACE_MOVINGAI_DIR;

struct Query {
  ExactPoint2 start, goal;
};

struct World {
  std::string name;
  Scene scene;
  std::vector<Query> queries;
};

ExactPoint2 centre(const GridMap& grid, int x, int y) { return cell_centre(grid, Cell{x, y}); }

World movingai(const std::string& name) {
  const GridMap grid = GridMap::read(kMovingAi + "/" + name + ".map");
  World w{name, polygon_map(grid), {}};
  for (const Scenario& s : parse_scenarios(read_text_file(kMovingAi + "/" + name + ".map.scen"))) {
    w.queries.push_back({cell_centre(grid, s.start), cell_centre(grid, s.goal)});
  }
  return w;
}

// A 1024 x 1024 map of 9,000 random blocked rectangles (2 to 7 cells a side, about 17 % of the map
// blocked) with sealed pockets: free cells walled in by a ring of blocked cells. Queries: 1,000
// pairs of random free cells (`sealed` = false) or from a random free cell into a pocket.
GridMap generated_grid() {
  constexpr int kSide = 1024;
  GridMap grid(kSide, kSide);
  std::mt19937_64 rng(2017);
  std::uniform_int_distribution<int> at(0, kSide - 1), size(2, 7);
  for (int i = 0; i < 9000; ++i) {
    const int x0 = at(rng), y0 = at(rng), w = size(rng), h = size(rng);
    for (int y = y0; y < std::min(kSide, y0 + h); ++y) {
      for (int x = x0; x < std::min(kSide, x0 + w); ++x) grid.set_blocked(x, y, true);
    }
  }
  for (int i = 0; i < 64; ++i) {
    const int cx = 2 + at(rng) % (kSide - 4), cy = 2 + at(rng) % (kSide - 4);
    for (int y = cy - 2; y <= cy + 2; ++y) {
      for (int x = cx - 2; x <= cx + 2; ++x) grid.set_blocked(x, y, std::max(std::abs(x - cx), std::abs(y - cy)) == 2);
    }
  }
  return grid;
}

World generated(bool sealed) {
  const GridMap grid = generated_grid();
  World w{sealed ? "generated-sealed" : "generated", polygon_map(grid), {}};
  std::mt19937_64 rng(sealed ? 11 : 7);
  std::uniform_int_distribution<int> at(0, grid.width() - 1);
  auto free_cell = [&](int& x, int& y) {
    do {
      x = at(rng);
      y = at(rng);
    } while (!grid.free(x, y));
  };
  // The pockets' centres: a free cell whose eight neighbours are all blocked.
  std::vector<std::pair<int, int>> pockets;
  for (int y = 1; y + 1 < grid.height() && sealed; ++y) {
    for (int x = 1; x + 1 < grid.width(); ++x) {
      bool walled = grid.free(x, y);
      for (int dy = -1; dy <= 1 && walled; ++dy) {
        for (int dx = -1; dx <= 1 && walled; ++dx) walled = (dx == 0 && dy == 0) || !grid.free(x + dx, y + dy);
      }
      if (walled) pockets.emplace_back(x, y);
    }
  }
  const int count = sealed ? 100 : 1000;
  for (int i = 0; i < count; ++i) {
    int sx, sy, gx, gy;
    free_cell(sx, sy);
    if (sealed) {
      std::tie(gx, gy) = pockets[static_cast<std::size_t>(i) % pockets.size()];
    } else {
      free_cell(gx, gy);
    }
    w.queries.push_back({centre(grid, sx, sy), centre(grid, gx, gy)});
  }
  return w;
}

// The worst case for a search that follows a corridor: a square spiral of 1-cell-wide walls
// with 1-cell corridors on a 256 x 256 map, from the outside to the centre.
World spiral() {
  constexpr int kSide = 256;
  GridMap grid(kSide, kSide);
  // Rings of walls at every other cell, each ring opened at one corner, the openings
  // alternating sides, so the corridor runs round every ring in turn.
  for (int r = 1; kSide - 1 - 2 * r >= 4; r += 2) {  // the innermost ring leaves a free centre
    const int lo = r, hi = kSide - 1 - r;
    for (int k = lo; k <= hi; ++k) {
      grid.set_blocked(k, lo, true);
      grid.set_blocked(k, hi, true);
      grid.set_blocked(lo, k, true);
      grid.set_blocked(hi, k, true);
    }
    if ((r / 2) % 2 == 0) grid.set_blocked(lo + 1, lo, false);
    else grid.set_blocked(hi - 1, hi, false);
  }
  World w{"spiral", polygon_map(grid), {}};
  for (int i = 0; i < 10; ++i) w.queries.push_back({centre(grid, 0, i), centre(grid, kSide / 2, kSide / 2)});
  return w;
}

// The worst case for preparing a map of rectangles: 9,000 rectangles (2 to 7 a side) on the
// 1024 x 1024 map at positions in 1/64 units, so nearly every one brings new coordinates; the
// grid of their coordinates is quadratic in them (the sweeps stay O((n + b) log n)).
World scattered() {
  constexpr int kSide = 1024;
  Scene scene;
  scene.bounds = ExactBox2{{Decimal(0), Decimal(0)}, {Decimal(kSide), Decimal(kSide)}};
  std::mt19937_64 rng(2017);
  std::uniform_int_distribution<int> at(0, (kSide - 8) * 64), size(2 * 64, 7 * 64);
  auto units = [](int v) { return Decimal::from_double(v / 64.0); };  // exact: dyadic
  for (int i = 0; i < 9000; ++i) {
    const int x0 = at(rng), y0 = at(rng);
    scene.obstacles.push_back(
        {"r" + std::to_string(i), PolygonWithHoles{make_rectangle(units(x0), units(y0), units(size(rng)), units(size(rng))), {}}});
  }
  return World{"scattered", std::move(scene), {}};
}

// The sweeps' own worst case: 90 horizontal and 90 vertical bars across the whole map, every
// edge crossing every sweep line and the boundary a lattice of 8,100 holes (33,124 vertices).
World bars() {
  constexpr int kBars = 90, kSide = 4 * kBars + 4;
  Scene scene;
  scene.bounds = ExactBox2{{Decimal(0), Decimal(0)}, {Decimal(kSide), Decimal(kSide)}};
  for (int i = 0; i < kBars; ++i) {
    scene.obstacles.push_back({"h" + std::to_string(i), PolygonWithHoles{make_rectangle(1, 4 * i + 2, kSide - 2, 1), {}}});
    scene.obstacles.push_back({"v" + std::to_string(i), PolygonWithHoles{make_rectangle(4 * i + 2, 1, 1, kSide - 2), {}}});
  }
  return World{"bars", std::move(scene), {}};
}

// The line-of-sight walk's worst case: it crosses the whole map and then finds the segment
// blocked, so all of it comes on top of the search. 1-cell pillars every 8 cells (841 of them)
// on a 256 x 256 map, a wall across the map at x = 240 open only at the top; queries along the
// channels between pillar rows (the segment meets no pillar and no vertex) from x = 0.5 to a
// goal behind the wall: the walk crosses 95-165 triangles, then meets the wall.
World pillars() {
  constexpr int kSide = 256;
  GridMap grid(kSide, kSide);
  for (int y = 4; y < 232; y += 8) {
    for (int x = 4; x < 232; x += 8) grid.set_blocked(x, y, true);
  }
  for (int y = 8; y < kSide; ++y) grid.set_blocked(240, y, true);  // rows count down: open at the top
  World w{"pillars", polygon_map(grid), {}};
  // Grid row 255 - 8 j (its centres at y = 8 j + 0.5) holds no pillar.
  for (int j = 1; j < 28; ++j) {
    const int row = kSide - 1 - 8 * j;
    w.queries.push_back({centre(grid, 0, row), centre(grid, 248, row)});
  }
  return w;
}

const World& world(int index) {
  static std::map<int, World> worlds;
  auto it = worlds.find(index);
  if (it != worlds.end()) return it->second;
  World w = index == 0   ? movingai("arena")
            : index == 1 ? movingai("den520d")
            : index == 2 ? movingai("brc202d")
            : index == 3 ? generated(false)
            : index == 4 ? generated(true)
            : index == 5 ? spiral()
            : index == 6 ? scattered()
            : index == 7 ? bars()
                         : pillars();
  return worlds.emplace(index, std::move(w)).first->second;
}

struct Engine {
  std::unique_ptr<NavigationMesh> mesh;
  std::unique_ptr<VisibilityGraph> graph;
  ShortestPath query(const Query& q) const {
    return mesh ? mesh->shortest_path(q.start, q.goal) : graph->shortest_path(q.start, q.goal);
  }
  std::size_t vertices() const { return mesh ? mesh->vertex_count() : graph->vertex_count(); }
};

// engine: 0 the visibility graph, 1 the mesh, 2 the mesh without its line-of-sight walk (the
// interval search on every query).
Engine build(const World& w, int engine, Pinches pinches) {
  Engine e;
  const bool mesh = engine != 0;
  if (mesh) e.mesh = std::make_unique<NavigationMesh>(w.scene, NavigationMeshOptions{{}, 0.0, pinches, engine == 1});
  else e.graph = std::make_unique<VisibilityGraph>(w.scene, VisibilityOptions{VisibilityMethod::sweep, {}, 0.0, 1, pinches});
  return e;
}

const char* const kWorlds[] = {"arena", "den520d", "brc202d", "generated", "generated-sealed", "spiral", "scattered", "bars", "pillars"};

// Arguments: world, engine (1 mesh, 0 graph). Everything before the first query. (Memory is
// measured by the app, `visgraph MAP.poly --queries Q`, from the process's peak resident set: a
// resident-set difference inside this process reuses freed pages and says little.)
void BM_Prepare(benchmark::State& state) {
  const World& w = world(static_cast<int>(state.range(0)));
  const bool mesh = state.range(1) != 0;
  std::size_t vertices = 0;
  for (auto _ : state) {
    const Engine e = build(w, mesh ? 1 : 0, Pinches::closed);
    vertices = e.vertices();
    benchmark::DoNotOptimize(vertices);
  }
  state.counters["vertices"] = static_cast<double>(vertices);
  state.SetLabel(std::string(kWorlds[state.range(0)]) + (mesh ? " mesh" : " graph"));
}

// Arguments: world, engine (0 graph, 1 mesh, 2 mesh searching every query), pinches (1 closed,
// 0 open). Each iteration answers every query once; the counters are over every query of every
// iteration.
void BM_Queries(benchmark::State& state) {
  const World& w = world(static_cast<int>(state.range(0)));
  const int engine = static_cast<int>(state.range(1));
  const bool mesh = engine != 0;
  const Engine e = build(w, engine, state.range(2) != 0 ? Pinches::closed : Pinches::open);
  std::vector<double> seconds;
  std::size_t found = 0;
  for (auto _ : state) {
    for (const Query& q : w.queries) {
      const auto t0 = std::chrono::steady_clock::now();
      const ShortestPath p = e.query(q);
      seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      found += p.status == PathStatus::found;
      benchmark::DoNotOptimize(p.length);
    }
  }
  std::sort(seconds.begin(), seconds.end());
  double total = 0;
  for (double s : seconds) total += s;
  state.counters["median_us"] = seconds.empty() ? 0.0 : seconds[seconds.size() / 2] * 1e6;
  state.counters["mean_us"] = seconds.empty() ? 0.0 : total / static_cast<double>(seconds.size()) * 1e6;
  state.counters["max_us"] = seconds.empty() ? 0.0 : seconds.back() * 1e6;
  state.counters["found_share"] = seconds.empty() ? 0.0 : static_cast<double>(found) / static_cast<double>(seconds.size());
  state.counters["vertices"] = static_cast<double>(e.vertices());
  state.SetLabel(std::string(kWorlds[state.range(0)]) + (engine == 2 ? " mesh search only" : mesh ? " mesh" : " graph") +
                 (state.range(2) ? " closed" : " open"));
}

// The graph is left out on the generated maps: its build there takes minutes (O(n^2 log n)
// with n > 30,000; see docs/performance.md).
BENCHMARK(BM_Prepare)->ArgsProduct({{0, 1, 2, 3, 5, 8}, {1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Prepare)->ArgsProduct({{6, 7}, {1}})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Prepare)->ArgsProduct({{0, 1, 2, 5}, {0}})->Unit(benchmark::kMillisecond)->Iterations(1);
// The arena's 160 queries take a fraction of a millisecond: 50 rounds for a steadier median.
BENCHMARK(BM_Queries)->ArgsProduct({{0}, {1, 2}, {0, 1}})->Unit(benchmark::kMillisecond)->Iterations(50);
BENCHMARK(BM_Queries)->ArgsProduct({{1, 2, 3, 4, 5, 8}, {1, 2}, {0, 1}})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Queries)->ArgsProduct({{0, 1, 2, 5}, {0}, {1}})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

// With CSPACE_BENCH_WRITE_MAP=FILE, also writes the generated map as a MovingAI .map (for
// `cspace-convert FILE -o FILE.poly` and `visgraph FILE.poly --queries ...`, which report the
// peak resident memory).
int main(int argc, char** argv) {
  if (const char* path = std::getenv("CSPACE_BENCH_WRITE_MAP")) {
    std::ofstream(path) << generated_grid().to_movingai();
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
