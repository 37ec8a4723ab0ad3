// SPDX-License-Identifier: MIT
// Grid A* (octile heuristic, octile costs, no corner cutting) on the arena scenarios and on a
// generated 513 x 513 maze: node expansions per second, single-threaded.
#include <cspace/grid.hpp>
#include <cspace/scene_io.hpp>

#include <benchmark/benchmark.h>

#include <random>

namespace {

using namespace cspace;

const std::string kMovingAi = CSPACE_MOVINGAI_DIR;

// A perfect maze (randomised depth-first search) of 256 x 256 rooms: corridors one cell wide
// between walls one cell thick, 513 x 513 cells in all.
GridMap maze(int rooms, std::uint64_t seed) {
  const int size = 2 * rooms + 1;
  GridMap map(size, size);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) map.set_blocked(x, y, true);
  }
  std::mt19937_64 rng(seed);
  std::vector<char> seen(static_cast<std::size_t>(rooms) * rooms, 0);
  std::vector<std::pair<int, int>> stack{{0, 0}};
  seen[0] = 1;
  map.set_blocked(1, 1, false);
  const int steps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  while (!stack.empty()) {
    const auto [x, y] = stack.back();
    int options[4], count = 0;
    for (int k = 0; k < 4; ++k) {
      const int nx = x + steps[k][0], ny = y + steps[k][1];
      if (nx >= 0 && ny >= 0 && nx < rooms && ny < rooms && !seen[static_cast<std::size_t>(ny) * rooms + nx]) options[count++] = k;
    }
    if (count == 0) {
      stack.pop_back();
      continue;
    }
    const int k = options[std::uniform_int_distribution<int>(0, count - 1)(rng)];
    const int nx = x + steps[k][0], ny = y + steps[k][1];
    seen[static_cast<std::size_t>(ny) * rooms + nx] = 1;
    map.set_blocked(2 * x + 1 + steps[k][0], 2 * y + 1 + steps[k][1], false);
    map.set_blocked(2 * nx + 1, 2 * ny + 1, false);
    stack.emplace_back(nx, ny);
  }
  // Knock out some walls so there are many routes (a braided maze, as game maps have loops).
  std::uniform_int_distribution<int> cell(1, size - 2);
  for (int i = 0; i < rooms * rooms / 10; ++i) map.set_blocked(cell(rng), cell(rng), false);
  return map;
}

void run(benchmark::State& state, const GridMap& map, const std::vector<std::pair<Cell, Cell>>& problems) {
  GridSearch engine(map, GridMoves{8, true, false});
  const Heuristic octile = Heuristic::parse("octile");
  std::size_t expansions = 0;
  for (auto _ : state) {
    for (const auto& [a, b] : problems) {
      const GridPath p = engine.search(a, b, octile);
      expansions += p.expansions;
      benchmark::DoNotOptimize(p.cost);
    }
  }
  state.counters["expansions_per_second"] =
      benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
  state.counters["expansions_per_pass"] = static_cast<double>(expansions) / static_cast<double>(state.iterations());
}

void BM_ArenaScenarios(benchmark::State& state) {
  const GridMap map = GridMap::read(kMovingAi + "/arena.map");
  std::vector<std::pair<Cell, Cell>> problems;
  for (const Scenario& s : parse_scenarios(read_text_file(kMovingAi + "/arena.map.scen"))) problems.emplace_back(s.start, s.goal);
  run(state, map, problems);
}
BENCHMARK(BM_ArenaScenarios)->Unit(benchmark::kMillisecond);

void BM_Maze513(benchmark::State& state) {
  const GridMap map = maze(256, 17);
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> room(0, 255);
  std::vector<std::pair<Cell, Cell>> problems;
  while (problems.size() < 20) {
    const Cell a{2 * room(rng) + 1, 2 * room(rng) + 1}, b{2 * room(rng) + 1, 2 * room(rng) + 1};
    if (std::abs(a.x - b.x) + std::abs(a.y - b.y) > 400) problems.emplace_back(a, b);
  }
  run(state, map, problems);
}
BENCHMARK(BM_Maze513)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
