// SPDX-License-Identifier: MIT
// Overlap analysis on random rectangles, and Minkowski sums of a 256-vertex non-convex polygon.
#include <cspace/minkowski.hpp>
#include <cspace/overlap.hpp>

#include "cspace/random_polygons.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace cspace;

// n rectangles with sides in [0.2, 1.2] placed uniformly in a square whose area grows with n,
// so the density (and the number of meeting pairs per obstacle) stays the same at every n.
Scene random_rectangles(int n) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(n));
  const double side = 2.0 * std::sqrt(static_cast<double>(n));
  std::uniform_real_distribution<double> where(0.0, side), size(0.2, 1.2);
  Scene scene;
  for (int i = 0; i < n; ++i) {
    scene.obstacles.push_back({"R" + std::to_string(i),
                               {make_rectangle(test::decimal(where(rng)), test::decimal(where(rng)),
                                               test::decimal(size(rng)), test::decimal(size(rng))),
                                {}}});
  }
  return scene;
}

const Polygon& box_robot() {
  static const Polygon robot = make_rectangle(Decimal::parse("-0.5"), Decimal::parse("-0.25"), Decimal(1),
                                              Decimal::parse("0.5"));
  return robot;
}

void BM_OverlapRandomRectangles(benchmark::State& state) {
  const Scene scene = random_rectangles(static_cast<int>(state.range(0)));
  std::size_t pairs = 0, candidates = 0;
  for (auto _ : state) {
    const OverlapAnalysis a = analyse_overlaps(scene, box_robot());
    pairs = a.pairs.size();
    candidates = a.candidate_pairs;
    benchmark::DoNotOptimize(pairs);
  }
  state.counters["meeting_pairs"] = static_cast<double>(pairs);
  state.counters["candidates"] = static_cast<double>(candidates);
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_OverlapRandomRectangles)->Arg(100)->Arg(1000)->Arg(5000)->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNLogN);

// A 256-vertex star-shaped (non-convex) polygon and a non-convex robot of 4 or 16 vertices.
void BM_MinkowskiNonConvex(benchmark::State& state) {
  std::mt19937_64 rng(256);
  const Polygon big = test::random_star(rng, 0, 0, 256, 5.0, 10.0);
  const int robot_vertices = static_cast<int>(state.range(0));
  const auto method = static_cast<MinkowskiMethod>(state.range(1));
  const Polygon robot = test::random_star(rng, 0, 0, robot_vertices, 0.3, 1.0);
  std::size_t vertices = 0;
  for (auto _ : state) {
    const Region sum = minkowski_sum({big, {}}, {robot, {}}, method);
    vertices = sum.vertex_count();
    benchmark::DoNotOptimize(vertices);
  }
  state.counters["result_vertices"] = static_cast<double>(vertices);
  const char* names[] = {"automatic", "reduced_convolution", "full_convolution", "convex_pieces"};
  state.SetLabel(names[state.range(1)]);
}
BENCHMARK(BM_MinkowskiNonConvex)
    ->ArgsProduct({{4, 16},
                   {static_cast<int>(MinkowskiMethod::reduced_convolution),
                    static_cast<int>(MinkowskiMethod::full_convolution),
                    static_cast<int>(MinkowskiMethod::convex_pieces)}})
    ->Unit(benchmark::kMillisecond);

// One exact rotation, and one rotated C-obstacle (a rectangle and the box robot), by heading:
// a typical heading, and the worst family for rational approximations, headings next to an axis
// (CGAL's Stern-Brocot walk took seconds at 1e-5 degrees and did not finish closer).
const double kHeadings[] = {37.3, 1e-5, 90.0 - 1e-12, 180.0 + 1e-9};
const char* const kHeadingNames[] = {"typical 37.3 deg", "1e-5 deg from the axis", "1e-12 deg below 90",
                                     "1e-9 deg above 180"};

void BM_Rotation(benchmark::State& state) {
  const double theta = kHeadings[state.range(0)];
  for (auto _ : state) {
    const ExactRotation r = exact_rotation(theta);
    benchmark::DoNotOptimize(r.half_tangent);
  }
  state.SetLabel(kHeadingNames[state.range(0)]);
}
BENCHMARK(BM_Rotation)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

void BM_RotatedCObstacle(benchmark::State& state) {
  const double theta = kHeadings[state.range(0)];
  const Polygon obstacle = make_rectangle(Decimal(3), Decimal(3), Decimal(1), Decimal(4));
  for (auto _ : state) {
    const Region q = cobstacle({obstacle, {}}, box_robot(), theta);
    benchmark::DoNotOptimize(q.vertex_count());
  }
  state.SetLabel(kHeadingNames[state.range(0)]);
}
BENCHMARK(BM_RotatedCObstacle)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
