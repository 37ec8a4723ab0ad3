// SPDX-License-Identifier: MIT
// Visibility graph construction (naive, sweep, reduced) and one query, on random disjoint
// polygons with 250 to 4,000 vertices in all (the typical family), and on the sweep's worst
// cases: a comb and a spiral (many long edges cross every ray) and an aligned lattice (many
// vertices on every ray).
#include <cspace/visibility_graph.hpp>

#include "cspace/hard_scenes.hpp"
#include "cspace/random_polygons.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

namespace {

using namespace cspace;

// Star-shaped octagons (non-convex), one per cell of a square grid of 3 x 3 cells, so they are
// disjoint; `vertices` / 8 of them, start and goal at opposite corners of the bounds.
Scene random_polygons(int vertices) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(vertices));
  const int count = vertices / 8;
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  Scene scene;
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (int i = 0; i < count; ++i) {
    const double cx = 3.0 * (i % side) + 1.5 + jitter(rng), cy = 3.0 * (i / side) + 1.5 + jitter(rng);
    scene.obstacles.push_back({"P" + std::to_string(i), {test::random_star(rng, cx, cy, 8, 0.6, 1.2), {}}});
  }
  const Decimal far = Decimal(3 * side);
  scene.bounds = ExactBox2{{Decimal(0), Decimal(0)}, {far, far}};
  scene.start = Placement{{Decimal::parse("0.05"), Decimal::parse("0.05")}, {}};
  scene.goal = Placement{{far - Decimal::parse("0.05"), far - Decimal::parse("0.05")}, {}};
  return scene;
}

enum Family { stars, comb, spiral, lattice };
const char* const kFamilies[] = {"stars", "comb", "spiral", "lattice"};

Scene family_scene(int family, int vertices) {
  switch (family) {
    case comb: return test::comb_scene(vertices);
    case spiral: return test::spiral_scene(vertices);
    case lattice: return test::lattice_scene(vertices);
    default: return random_polygons(vertices);
  }
}

// Arguments: family, obstacle vertices, method.
void BM_Build(benchmark::State& state) {
  const Scene scene = family_scene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const auto method = static_cast<VisibilityMethod>(state.range(2));
  std::size_t vertices = 0, edges = 0;
  double visibility = 0;
  for (auto _ : state) {
    const VisibilityGraph graph(scene, {method, {}, 0.0});
    vertices = graph.vertex_count();
    edges = graph.edge_count();
    visibility = graph.visibility_seconds() / graph.build_seconds();
    benchmark::DoNotOptimize(edges);
  }
  state.counters["graph_vertices"] = static_cast<double>(vertices);
  state.counters["graph_edges"] = static_cast<double>(edges);
  state.counters["visibility_share"] = visibility;  // of the build time, the sweeps' share
  const char* names[] = {"naive", "sweep", "reduced"};
  state.SetLabel(std::string(kFamilies[state.range(0)]) + " " + names[state.range(2)]);
}
constexpr int kSweep = static_cast<int>(VisibilityMethod::sweep);
constexpr int kReduced = static_cast<int>(VisibilityMethod::reduced);
constexpr int kNaive = static_cast<int>(VisibilityMethod::naive);
BENCHMARK(BM_Build)
    ->ArgsProduct({{stars, comb, spiral, lattice}, {250, 500, 1000, 2000, 4000}, {kSweep, kReduced}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Build)->ArgsProduct({{comb}, {3200, 8000}, {kSweep}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Build)
    ->ArgsProduct({{stars, comb}, {250, 500, 1000, 2000}, {kNaive}})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

// Arguments: family, obstacle vertices, method. Stars: the typical family (paths of a few
// segments); spiral: the query's worst case for the path's work (the path winds through the
// whole corridor, one segment per two vertices, and its exact length sums them all).
void BM_Query(benchmark::State& state) {
  const int family = static_cast<int>(state.range(0));
  const Scene scene = family_scene(family, static_cast<int>(state.range(1)));
  const auto method = static_cast<VisibilityMethod>(state.range(2));
  const VisibilityGraph graph(scene, {method, {}, 0.0});
  std::size_t settled = 0, segments = 0;
  for (auto _ : state) {
    const ShortestPath p = graph.shortest_path(scene.start->position, scene.goal->position);
    settled = p.settled;
    segments = p.points.empty() ? 0 : p.points.size() - 1;
    benchmark::DoNotOptimize(settled);
  }
  state.counters["settled"] = static_cast<double>(settled);
  state.counters["segments"] = static_cast<double>(segments);
  state.SetLabel(std::string(kFamilies[family]) + (method == VisibilityMethod::reduced ? " reduced" : " sweep"));
}
BENCHMARK(BM_Query)
    ->ArgsProduct({{stars, spiral},
                   {250, 1000, 4000},
                   {static_cast<int>(VisibilityMethod::sweep), static_cast<int>(VisibilityMethod::reduced)}})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
