// SPDX-License-Identifier: MIT
// Reading and validating an obstacle with many holes, through the .scene reader: a lattice of
// small square holes (the typical family) and a stack of long thin holes that all cross every
// vertical line (the worst family for a sweep: every hole's edges are active at once).
#include <cspace/scene_io.hpp>

#include <benchmark/benchmark.h>

#include <string>

namespace {

using namespace cspace;

std::string lattice_holes(int holes) {
  int side = 1;
  while (side * side < holes) ++side;
  std::string text = "obstacle O 0 0 " + std::to_string(2 * side + 1) + " 0 " + std::to_string(2 * side + 1) + " " +
                     std::to_string(2 * side + 1) + " 0 " + std::to_string(2 * side + 1) + "\n";
  for (int k = 0; k < holes; ++k) {
    const int x = 2 * (k % side) + 1, y = 2 * (k / side) + 1;
    text += "hole O " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(x + 1) + " " +
            std::to_string(y) + " " + std::to_string(x + 1) + " " + std::to_string(y + 1) + " " +
            std::to_string(x) + " " + std::to_string(y + 1) + "\n";
  }
  return text;
}

std::string stacked_holes(int holes) {
  const std::string top = std::to_string(2 * holes + 1);
  std::string text = "obstacle O 0 0 1000 0 1000 " + top + " 0 " + top + "\n";
  for (int k = 0; k < holes; ++k) {
    const std::string y0 = std::to_string(2 * k + 1), y1 = std::to_string(2 * k + 2);
    // A long sliver, slightly tilted so no two edges are parallel to the sweep.
    text += "hole O 1 " + y0 + " 999 " + y0 + ".5 999 " + y1 + " 1 " + y1 + "\n";
  }
  return text;
}

void BM_ReadHoles(benchmark::State& state) {
  const int holes = static_cast<int>(state.range(1));
  const std::string text = state.range(0) == 0 ? lattice_holes(holes) : stacked_holes(holes);
  for (auto _ : state) {
    const Scene s = parse_scene(text, "holes.scene");
    benchmark::DoNotOptimize(s.obstacles.front().shape.holes.size());
  }
  state.SetLabel(state.range(0) == 0 ? "lattice of square holes" : "stacked long holes");
  state.SetComplexityN(holes);
}
BENCHMARK(BM_ReadHoles)->ArgsProduct({{0, 1}, {100, 1000, 10000}})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
