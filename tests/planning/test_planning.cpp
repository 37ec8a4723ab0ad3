// SPDX-License-Identifier: MIT
// cspace::planning: every planner on the write-up's worlds (point, the 1 x 0.5 box, a 0.3 x 0.3
// square), each path checked densely with exact geometry (CGAL regions, not FCL); RTP's tree;
// errors.
#include <cspace/cspace.hpp>
#include <cspace/planning/ompl.hpp>
#include <cspace/planning/plan.hpp>

#include "horn.hpp"

#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <optional>
#include <random>
#include <string>

namespace cspace::planning {
namespace {

Scene scene(const std::string& name) { return read_scene_file(std::string(CSPACE_DATA_DIR) + "/" + name); }

Polygon placed(const std::vector<Point2>& body, const State& s) {
  const Eigen::Rotation2Dd turn(s[2]);
  Polygon out;
  for (const Point2& v : body) {
    const Point2 p = turn * v + Point2(s[0], s[1]);
    out.vertices.push_back({Decimal::from_double(p.x()), Decimal::from_double(p.y())});
  }
  return out;
}

// The exact verdict on one state: the robot (a point: a tiny square around it, 1e-9 wide) is
// disjoint from every obstacle and strictly inside the bounds, decided by CGAL on the placed
// doubles read exactly.
bool exactly_free(const Scene& s, const std::vector<Point2>& body, const State& state) {
  std::vector<Point2> shape = body;
  State pose = state;
  if (body.empty()) {
    shape = {{-5e-10, -5e-10}, {5e-10, -5e-10}, {5e-10, 5e-10}, {-5e-10, 5e-10}};
    pose = {state[0], state[1], 0.0};
  }
  const Polygon robot = placed(shape, pose);
  const ExactBox2 rb = bounding_box(robot);
  const Point2 lo = rb.min.approx(), hi = rb.max.approx();
  std::optional<Region> r;
  for (const Obstacle& o : s.obstacles) {
    // Boxes more than 1e-6 apart (in doubles, far above their rounding) are apart exactly too.
    const ExactBox2 ob = bounding_box(o.shape.outer);
    const Point2 olo = ob.min.approx(), ohi = ob.max.approx();
    if (olo.x() > hi.x() + 1e-6 || lo.x() > ohi.x() + 1e-6 || olo.y() > hi.y() + 1e-6 || lo.y() > ohi.y() + 1e-6) continue;
    if (!r) r.emplace(robot);
    if (relate(*r, Region{o.shape}).contact != Contact::disjoint) return false;
  }
  if (s.bounds) {
    for (const ExactPoint2& v : robot.vertices) {
      if (!(s.bounds->min.x < v.x && v.x < s.bounds->max.x && s.bounds->min.y < v.y && v.y < s.bounds->max.y)) return false;
    }
  }
  return true;
}

// Every path motion sampled densely (states at most 0.005 apart in position and 0.005 rad in
// heading), every sample exactly free.
void expect_exactly_free(const Scene& s, const std::vector<Point2>& body, const std::vector<State>& path, const std::string& what) {
  ASSERT_GE(path.size(), 2u) << what;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const State &a = path[i - 1], &b = path[i];
    const double turn = a.size() == 3 ? std::remainder(b[2] - a[2], 2 * M_PI) : 0.0;
    const double far = std::max(std::hypot(b[0] - a[0], b[1] - a[1]), std::fabs(turn));
    const int n = std::max(1, static_cast<int>(std::ceil(far / 0.005)));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      State q{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])};
      if (a.size() == 3) q.push_back(a[2] + t * turn);
      ASSERT_TRUE(exactly_free(s, body, q)) << what << ": motion " << i << " at " << t;
    }
  }
}

// Time limits are for an optimized build; `scripts/test --sanitize` sets CSPACE_TIME_SCALE (the
// sanitizers make every check several times slower).
double time_scale() {
  const char* scale = std::getenv("CSPACE_TIME_SCALE");
  const double v = scale ? std::atof(scale) : 1.0;
  return v >= 1 ? v : 1.0;
}

// Planners that plan until their time is up (asymptotically optimal ones) get a short limit;
// the others stop at their first solution.
double time_for(const std::string& planner) {
  double t = 10.0;
  if (planner == "SPARS" || planner == "SPARStwo") {
    t = 2.0;
  } else {
    for (const char* optimal : {"RRTstar", "InformedRRTstar", "BITstar", "ABITstar", "AITstar", "PRM", "PRMstar",
                                "LazyPRMstar", "RRTsharp", "RRTXstatic", "LBTRRT"}) {
      if (planner == optimal) t = 0.3;
    }
  }
  return time_scale() * t;
}

TEST(Planning, EveryPlannerSolvesTheWriteUpsWorldsWithExactlyFreePaths) {
  const std::vector<std::pair<std::string, std::vector<Point2>>> robots{
      {"point", {}},
      {"1 x 0.5 box", {{-0.5, -0.25}, {0.5, -0.25}, {0.5, 0.25}, {-0.5, 0.25}}},
      {"0.3 x 0.3 square", {{-0.15, -0.15}, {0.15, -0.15}, {0.15, 0.15}, {-0.15, 0.15}}}};
  int plans = 0;
  for (const char* world : {"env1.scene", "env2.scene"}) {
    const Scene s = scene(world);
    for (const auto& robot : robots) {
      const std::string& name = robot.first;
      const std::vector<Point2>& body = robot.second;  // (a structured binding cannot be captured in C++17)
      Problem problem = body.empty() ? Problem::point(s, {1, 1}, {9, 9})
                                     : Problem::rigid(s, CollisionRobot::rigid(Robot{"r", [&] {
                                                        Polygon p;
                                                        for (const Point2& v : body) p.vertices.push_back({Decimal::from_double(v.x()), Decimal::from_double(v.y())});
                                                        return p;
                                                      }()}),
                                                      Pose2{{1, 1}, 0}, Pose2{{9, 9}, 0});
      for (const std::string& planner : planner_names()) {
        PlanRequest request;
        request.planner = planner;
        request.time = time_for(planner);
        const PlanResult r = plan(problem, request);
        const std::string what = std::string(world) + ", " + name + ", " + planner;
        EXPECT_EQ(r.status, PlanStatus::exact) << what;
        if (r.status != PlanStatus::exact) continue;
        EXPECT_TRUE(r.certified) << what;
        EXPECT_GT(r.state_checks + r.motion_checks, 0u) << what;
        expect_exactly_free(s, body, r.path, what);
        // The path joins the start to the goal.
        EXPECT_NEAR(r.path.front()[0], 1, 1e-12) << what;
        EXPECT_NEAR(r.path.back()[0], 9, 1e-9) << what;
        EXPECT_NEAR(r.path.back()[1], 9, 1e-9) << what;
        ++plans;
      }
    }
  }
  std::printf("%d plans, every path exactly free\n", plans);
}

// The motion a planner asks about is the one checked: OMPL's SE(2) interpolation turns the
// heading as the collision world does (the shorter way; a half turn exactly keeps the sign of
// the difference), and an L robot planned through a half turn beside an obstacle has an exactly
// free path.
TEST(Planning, HeadingsTurnTheWayTheyAreChecked) {
  auto space = std::make_shared<ompl::base::SE2StateSpace>();
  ompl::base::RealVectorBounds bounds(2);
  bounds.setLow(0);
  bounds.setHigh(10);
  space->setBounds(bounds);
  ompl::base::ScopedState<ompl::base::SE2StateSpace> a(space), b(space), m(space);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI), t(0, 1);
  std::vector<std::pair<double, double>> pairs{{M_PI / 2, -M_PI / 2}, {-M_PI / 2, M_PI / 2}, {0, -M_PI}, {-M_PI, 0}};
  for (int i = 0; i < 1000; ++i) pairs.emplace_back(yaw(rng), yaw(rng));
  for (const auto& [from, to] : pairs) {
    a->setYaw(from);
    b->setYaw(to);
    const double s = t(rng);
    space->interpolate(a.get(), b.get(), s, m.get());
    const double ours = from + s * std::remainder(to - from, 2 * M_PI);
    EXPECT_NEAR(std::remainder(m->getYaw() - ours, 2 * M_PI), 0.0, 1e-12) << from << " -> " << to << " at " << s;
  }
  const Scene s = read_scene_file(std::string(CSPACE_TEST_DATA_DIR) + "/half-turn.scene");
  const Scene l = read_scene_file(std::string(CSPACE_DATA_DIR) + "/robots/l-shape.scene");
  std::vector<Point2> body;
  for (const ExactPoint2& v : l.robot->shape.vertices) body.push_back(v.approx());
  const Problem problem = Problem::rigid(s, CollisionRobot::rigid(*l.robot), Pose2{{5, 5}, M_PI / 2}, Pose2{{5, 5}, -M_PI / 2});
  for (const char* planner : {"RTP", "RRTConnect"}) {
    PlanRequest request;
    request.planner = planner;
    request.time = 10;
    const PlanResult r = plan(problem, request);
    ASSERT_EQ(r.status, PlanStatus::exact) << planner;
    expect_exactly_free(s, body, r.path, std::string("half turn, ") + planner);
  }
}

TEST(Planning, SimplifiedPathsAreNoLongerAndStillFree) {
  const Scene s = scene("env2.scene");
  const Problem problem = Problem::point(s, {1, 1}, {9, 9});
  PlanRequest request;
  request.planner = "RRT";
  request.simplify = true;
  const PlanResult r = plan(problem, request);
  ASSERT_EQ(r.status, PlanStatus::exact);
  EXPECT_LE(r.length, r.unsimplified_length + 1e-12);
  expect_exactly_free(s, {}, r.path, "simplified RRT");
  // No path can be shorter than the visibility graph's shortest.
  const VisibilityGraph graph(s);
  const double best = graph.shortest_path({Decimal::parse("1"), Decimal::parse("1")}, {Decimal::parse("9"), Decimal::parse("9")}).length;
  EXPECT_GE(r.length, best - 1e-9);
}

TEST(Planning, ErrorsNameWhatIsWrong) {
  const Scene s = scene("env1.scene");
  try {
    Problem::point(s, {3.5, 4}, {9, 9});
    FAIL() << "a start inside an obstacle was accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("the start (3.5, 4) collides with A"), std::string::npos) << e.what();
  }
  const Problem p = Problem::point(s, {1, 1}, {9, 9});
  PlanRequest request;
  request.planner = "NoSuchPlanner";
  try {
    plan(p, request);
    FAIL() << "an unknown planner was accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("known planners: ABITstar"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("RTP"), std::string::npos) << e.what();
  }
  request.planner = "RTP";
  request.parameters["goal_bias"] = "2";
  EXPECT_THROW(plan(p, request), InvalidArgument);
  request.parameters = {{"no_such_parameter", "1"}};
  EXPECT_THROW(plan(p, request), InvalidArgument);
}

// RTP on the 10-link horn chain, directly through OMPL: every tree edge is a valid motion (by
// the check the tree was grown with), every vertex but the root has one parent, and on a short
// limit the approximate path ends at the tree's state nearest the goal.
void check_rtp(MotionCheck mode, double seconds) {
  const Problem problem = testing::horn_problem(scene("chain-horn-10.scene"));
  const State& start = problem.start();
  const State& goal = problem.goal();
  const auto space = state_space(problem);
  const auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  use_cspace_checks(si, problem, mode);
  si->setup();
  auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
  ompl::base::ScopedState<> a(space), b(space);
  from_state(problem, start, a.get());
  from_state(problem, goal, b.get());
  pdef->setStartAndGoalStates(a, b);
  auto rtp = std::make_shared<RTP>(si);
  rtp->setProblemDefinition(pdef);
  rtp->setup();
  const ompl::base::PlannerStatus status = rtp->solve(seconds);
  // Certified: 0.01 s is far too short to pass the horn. Discrete: the goal may be reached at
  // once, by a motion whose checked states step over the 0.001-thick walls.
  if (mode == MotionCheck::certified) ASSERT_EQ(status, ompl::base::PlannerStatus::APPROXIMATE_SOLUTION);
  else ASSERT_TRUE(status == ompl::base::PlannerStatus::APPROXIMATE_SOLUTION || status == ompl::base::PlannerStatus::EXACT_SOLUTION);
  ompl::base::PlannerData data(si);
  rtp->getPlannerData(data);
  ASSERT_GE(data.numVertices(), 1u);
  EXPECT_EQ(data.numVertices(), rtp->treeSize());
  EXPECT_EQ(data.numEdges() + 1, data.numVertices());  // a tree on one root
  std::vector<int> parents(data.numVertices(), 0);
  double nearest = HUGE_VAL;
  const double resolution = si->getStateValidityCheckingResolution() * si->getMaximumExtent();
  for (unsigned int i = 0; i < data.numVertices(); ++i) {
    std::vector<unsigned int> to;
    data.getEdges(i, to);
    for (unsigned int j : to) {
      ++parents[j];
      // Discrete motions are OMPL's (the space's own steps), certified ones the world's.
      if (mode == MotionCheck::discrete) {
        EXPECT_TRUE(si->checkMotion(data.getVertex(i).getState(), data.getVertex(j).getState()));
      } else {
        EXPECT_TRUE(problem.motion_valid(to_state(problem, data.getVertex(i).getState()), to_state(problem, data.getVertex(j).getState()),
                                         mode, resolution)
                        .valid);
      }
    }
    nearest = std::min(nearest, si->distance(data.getVertex(i).getState(), b.get()));
  }
  int roots = 0;
  for (int p : parents) {
    EXPECT_LE(p, 1);
    roots += p == 0;
  }
  EXPECT_EQ(roots, 1);
  const auto path = pdef->getSolutionPath();
  ASSERT_TRUE(path);
  const auto* geometric = path->as<ompl::geometric::PathGeometric>();
  EXPECT_NEAR(si->distance(geometric->getState(geometric->getStateCount() - 1), b.get()), nearest, 1e-12);
  EXPECT_EQ(rtp->getPlannerProgressProperties().count("iterations INTEGER"), 1u);
  EXPECT_EQ(rtp->getPlannerProgressProperties().count("tree size INTEGER"), 1u);
  std::printf("RTP, %g s on the horn (%s): %zu iterations, tree of %zu states, nearest %.3f from the goal\n", seconds,
              mode == MotionCheck::certified ? "certified" : "discrete", rtp->iterations(), rtp->treeSize(), nearest);
}

TEST(Planning, RtpTreesAreValidConnectedAndApproximateToTheNearestState) {
  check_rtp(MotionCheck::discrete, 0.01);
  check_rtp(MotionCheck::certified, 0.01);
  check_rtp(MotionCheck::certified, 0.5);
}

}  // namespace
}  // namespace cspace::planning
