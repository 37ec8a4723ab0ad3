// SPDX-License-Identifier: MIT
// Collision checks per second (issue 13): the box robot in env2, 10- and 20-link chains in the
// horn channel, the box among N random obstacles (the broadphase's growth), and certified
// motions. Results: docs/performance.md.
#include <cspace/collision.hpp>
#include <cspace/scene_io.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>

namespace {

using namespace cspace;

std::vector<Pose2> random_poses(std::size_t n, double lo, double hi, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> c(lo, hi), t(-M_PI, M_PI);
  std::vector<Pose2> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back({{c(rng), c(rng)}, t(rng)});
  return out;
}

void BM_BoxEnv2(benchmark::State& state) {
  const CollisionWorld world(read_scene_file(std::string(CSPACE_DATA_DIR) + "/env2.scene"));
  const CollisionRobot box = CollisionRobot::box(1, 0.5);
  const std::vector<Pose2> poses = random_poses(4096, 0, 10, 1);
  std::size_t i = 0, hits = 0;
  for (auto _ : state) hits += world.collides(box, poses[i++ & 4095]).colliding;
  state.SetItemsProcessed(state.iterations());
  state.counters["colliding"] = static_cast<double>(hits) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_BoxEnv2);

// The box among N random 0.05-wide squares in a 10 x 10 world (typical: scattered), and the
// same N squares stacked in one column under the robot's path (every check overlaps many boxes
// of the tree's leaves: the broadphase's bad case).
void BM_BoxRandomObstacles(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool column = state.range(1) == 1;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> c(0, 10);
  std::string text = "bounds -1 -1 11 11\n";
  for (int k = 0; k < n; ++k) {
    const double x = column ? 5.0 + 0.01 * (k % 7) : c(rng), y = column ? 10.0 * k / n : c(rng);
    text += "rect R" + std::to_string(k) + " " + std::to_string(x) + " " + std::to_string(y) + " 0.005 0.005\n";
  }
  const CollisionWorld world(parse_scene(text));
  const CollisionRobot box = CollisionRobot::box(0.2, 0.1);
  const std::vector<Pose2> poses = random_poses(4096, 0, 10, 2);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(world.collides(box, poses[i++ & 4095]).colliding);
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(column ? "column" : "scattered");
}
BENCHMARK(BM_BoxRandomObstacles)->ArgsProduct({{10, 100, 1000, 10000}, {0, 1}});

void BM_ChainHorn(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Scene s = read_scene_file(std::string(CSPACE_DATA_DIR) + "/chain-horn-" + std::to_string(n) + ".scene");
  const CollisionWorld world(s);
  std::vector<ChainLink> links;
  for (std::size_t k = 0; k < s.chain->lengths.size(); ++k) links.push_back({s.chain->lengths[k].to_double(), 0.0});
  const CollisionRobot chain = CollisionRobot::chain(links);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> a(-M_PI, M_PI);
  std::vector<ChainPose> poses(1024, ChainPose{{{0, 0}, 0}, std::vector<double>(static_cast<std::size_t>(n))});
  for (ChainPose& p : poses) {
    for (double& q : p.joints) q = a(rng) / 4;  // mostly uncurled shapes, some free, some not
  }
  std::size_t i = 0, hits = 0;
  for (auto _ : state) hits += world.collides(chain, poses[i++ & 1023]).colliding;
  state.SetItemsProcessed(state.iterations());
  state.counters["colliding"] = static_cast<double>(hits) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_ChainHorn)->Arg(10)->Arg(20);

void BM_CertifiedMotionEnv2(benchmark::State& state) {
  const CollisionWorld world(read_scene_file(std::string(CSPACE_DATA_DIR) + "/env2.scene"));
  const CollisionRobot box = CollisionRobot::box(1, 0.5);
  const std::vector<Pose2> poses = random_poses(512, 0, 10, 4);
  std::size_t i = 0, checks = 0;
  for (auto _ : state) {
    const MotionResult r = world.motion_valid(box, poses[i & 511], poses[(i + 1) & 511], MotionCheck::certified);
    checks += r.checks;
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["checks_per_motion"] = static_cast<double>(checks) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_CertifiedMotionEnv2);

}  // namespace

BENCHMARK_MAIN();
