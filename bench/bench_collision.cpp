// SPDX-License-Identifier: MIT
// Collision checks per second (issue 13): the box robot in env2, 10- and 20-link chains in the
// horn channel, the box among N random obstacles (the broadphase's growth), and certified
// motions. Results: docs/performance.md.
#include <cspace/collision.hpp>
#include <cspace/scene_io.hpp>

#include <benchmark/benchmark.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>

#include <array>
#include <Eigen/Geometry>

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

// The floor: FCL's own box-box collide on two unit boxes, the cheapest narrowphase call a check
// makes: turned boxes with half of the poses overlapping (0), and boxes apart (1). Other
// figures are reported as multiples of it.
void BM_FclBoxBoxFloor(benchmark::State& state) {
  auto box = std::make_shared<fcl::Box<double>>(1, 1, 1);
  const fcl::CollisionObject<double> fixed(box);
  std::vector<fcl::CollisionObject<double>> moving;
  const bool apart = state.range(0) == 1;
  for (const Pose2& p : random_poses(256, apart ? 2.0 : -1.5, apart ? 4.0 : 1.5, 9)) {
    fcl::Transform3<double> t = fcl::Transform3<double>::Identity();
    t.linear() = Eigen::AngleAxisd(p.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    t.translation() = fcl::Vector3<double>(p.position.x(), p.position.y(), 0);
    moving.emplace_back(box, t);
  }
  const fcl::CollisionRequest<double> request;
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    fcl::CollisionResult<double> result;
    fcl::collide(&fixed, &moving[i++ & 255], request, result);
    hits += result.isCollision();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["colliding"] = static_cast<double>(hits) / static_cast<double>(state.iterations());
  state.SetLabel(apart ? "apart" : "half overlapping");
}
BENCHMARK(BM_FclBoxBoxFloor)->Arg(0)->Arg(1);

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

// The box among N obstacles in a 10 x 10 world, four families:
//  0 "fixed size": random 0.01-wide squares, so the covered area (and the share of colliding
//    poses) grows with N;
//  1 "constant density": random 0.3-wide squares, one per unit area in a world that grows with N
//    (side sqrt(N)), so a check meets the same neighbourhood at every N: only the broadphase's
//    own work grows;
//  2 "column": N squares stacked in one column (one deep branch of the tree);
//  3 "slivers": N parallel diagonal strips 0.001 wide across the whole world, the worst case of
//    any bounding-box broadphase: every strip's box is the world, so every check meets all N.
double world_side(int n, int family) { return family == 1 ? std::sqrt(static_cast<double>(n)) : 10.0; }

std::string obstacles_text(int n, int family) {
  const double side = world_side(n, family);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> c(0, side);
  std::string text = "bounds -1 -1 " + std::to_string(side + 1) + " " + std::to_string(side + 1) + "\n";
  for (int k = 0; k < n; ++k) {
    const std::string name = "R" + std::to_string(k);
    if (family == 3) {
      const double x = -10.0 + 20.0 * (k + 0.5) / n;
      text += "obstacle " + name + " " + std::to_string(x) + " 0 " + std::to_string(x + 0.001) + " 0 " + std::to_string(x + 10.001) +
              " 10 " + std::to_string(x + 10) + " 10\n";
      continue;
    }
    const double w = family == 1 ? 0.3 : 0.01;
    const double x = family == 2 ? 5.0 + 0.01 * (k % 7) : c(rng), y = family == 2 ? 10.0 * k / n : c(rng);
    text += "rect " + name + " " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(w) + " " + std::to_string(w) + "\n";
  }
  return text;
}

void BM_BoxRandomObstacles(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int family = static_cast<int>(state.range(1));
  const CollisionWorld world(parse_scene(obstacles_text(n, family)));
  const CollisionRobot box = CollisionRobot::box(0.2, 0.1);
  const std::vector<Pose2> poses = random_poses(4096, 0, world_side(n, family), 2);
  std::size_t i = 0, hits = 0;
  for (auto _ : state) hits += world.collides(box, poses[i++ & 4095]).colliding;
  state.SetItemsProcessed(state.iterations());
  state.counters["colliding"] = static_cast<double>(hits) / static_cast<double>(state.iterations());
  state.SetLabel(std::array<const char*, 4>{"fixed size", "constant density", "column", "slivers"}[static_cast<std::size_t>(family)]);
}
BENCHMARK(BM_BoxRandomObstacles)->ArgsProduct({{10, 100, 1000, 10000}, {0, 1, 2, 3}});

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

// Motions of the horn chain from its start to random nearby joint angles (within 10°), certified
// and discrete (OMPL's resolution, 0.01 of the joint space's extent): checks per motion and
// motions per second. The certified walk's worst case is a motion that grazes a wall: the
// clearance, and so the step, shrinks towards it.
void BM_ChainMotion(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool certified = state.range(1) == 1;
  const Scene s = read_scene_file(std::string(CSPACE_DATA_DIR) + "/chain-horn-" + std::to_string(n) + ".scene");
  const CollisionWorld world(s);
  std::vector<ChainLink> links;
  std::vector<double> start;
  for (std::size_t k = 0; k < s.chain->lengths.size(); ++k) {
    links.push_back({s.chain->lengths[k].to_double(), 0.0});
    start.push_back(s.chain->start_degrees[k].to_double() * M_PI / 180);
  }
  const CollisionRobot chain = CollisionRobot::chain(links);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> a(-M_PI / 18, M_PI / 18);
  std::vector<ChainPose> goals(256, ChainPose{{{0, 0}, 0}, start});
  for (ChainPose& p : goals) {
    for (double& q : p.joints) q += a(rng);
  }
  const ChainPose from{{{0, 0}, 0}, start};
  const double resolution = 0.01 * 2 * M_PI * n;  // OMPL: a fraction of the space's extent
  std::size_t i = 0, checks = 0, valid = 0;
  for (auto _ : state) {
    const MotionResult r = world.motion_valid(chain, from, goals[i++ & 255], certified ? MotionCheck::certified : MotionCheck::discrete,
                                              resolution);
    checks += r.checks;
    valid += r.valid;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["checks_per_motion"] = static_cast<double>(checks) / static_cast<double>(state.iterations());
  state.counters["valid"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
  state.SetLabel(certified ? "certified" : "discrete");
}
BENCHMARK(BM_ChainMotion)->ArgsProduct({{10, 20}, {0, 1}});

}  // namespace

BENCHMARK_MAIN();
