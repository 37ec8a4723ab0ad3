// SPDX-License-Identifier: MIT
#include <cspace/bug.hpp>
#include <cspace/visibility_graph.hpp>
#include <cspace/error.hpp>
#include <cspace/region.hpp>
#include <cspace/scene_io.hpp>

#include "cspace/random_polygons.hpp"
#include "trials.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace cspace {
namespace {

const std::string kData = CSPACE_DATA_DIR;

BugResult bug(const Scene& s, BugAlgorithm a, FollowSide side = FollowSide::left) {
  return run_bug(s, s.start->position, s.goal->position, {a, side});
}

TEST(Bug, OneSquareBetweenStartAndGoal) {
  const Scene s = parse_scene("bounds 0 0 10 10\nrect A 4 4 2 2\nstart 1 5\ngoal 9 5\n");
  // Bug 2: 3 to the square, half way round (1 + 2 + 1), 3 to the goal.
  for (auto side : {FollowSide::left, FollowSide::right}) {
    const BugResult b2 = bug(s, BugAlgorithm::bug2, side);
    ASSERT_EQ(b2.status, PathStatus::found);
    EXPECT_DOUBLE_EQ(b2.length, 10.0);
    ASSERT_EQ(b2.hits.size(), 1u);
    EXPECT_EQ(b2.hits[0], Point2(4, 5));
    EXPECT_EQ(b2.leaves[0], Point2(6, 5));
    EXPECT_EQ(b2.crossings, std::vector<int>{2});
    EXPECT_DOUBLE_EQ(b2.bound, 8 + 0.5 * 2 * 8);
    // Bug 1: the whole perimeter 8, then the shorter way (4) to (6, 5), the closest point.
    const BugResult b1 = bug(s, BugAlgorithm::bug1, side);
    ASSERT_EQ(b1.status, PathStatus::found);
    EXPECT_DOUBLE_EQ(b1.length, 3 + 8 + 4 + 3);
    EXPECT_EQ(b1.leaves[0], Point2(6, 5));
    EXPECT_DOUBLE_EQ(b1.bound, 8 + 1.5 * 8);
    EXPECT_TRUE(b1.bound_holds && b2.bound_holds);
  }
  // Left hand: round the square counter-clockwise, so first down to (4, 4).
  EXPECT_EQ(bug(s, BugAlgorithm::bug2, FollowSide::left).trace[2], Point2(4, 4));
  EXPECT_EQ(bug(s, BugAlgorithm::bug2, FollowSide::right).trace[2], Point2(4, 6));
}

TEST(Bug, UShapedObstacle) {
  const Scene s = read_scene_file(kData + "/bug-u.scene");
  const BugResult b2 = bug(s, BugAlgorithm::bug2);
  const BugResult b1 = bug(s, BugAlgorithm::bug1);
  ASSERT_EQ(b2.status, PathStatus::found);
  ASSERT_EQ(b1.status, PathStatus::found);
  // Bug 2: 5 down into the U, 1 + 4 + 2 + 6 + 3 round the left arm to (5, 2), 1 down.
  EXPECT_DOUBLE_EQ(b2.length, 5 + 1 + 4 + 2 + 6 + 3 + 1);
  // Bug 1: 5, the perimeter (6+6+2+4+2+4+2+6 = 32), back the shorter way (16) to (5, 2), 1.
  EXPECT_DOUBLE_EQ(b1.length, 5 + 32 + 16 + 1);
  EXPECT_LT(b2.length, b1.length);
  EXPECT_EQ(b1.perimeters, std::vector<double>{32});
}

TEST(Bug, SpiralWhereBug1IsShorter) {
  const Scene s = read_scene_file(kData + "/bug-spiral.scene");
  const BugResult b1 = bug(s, BugAlgorithm::bug1), b2 = bug(s, BugAlgorithm::bug2);
  ASSERT_EQ(b1.status, PathStatus::found);
  ASSERT_EQ(b2.status, PathStatus::found);
  EXPECT_LT(b1.length, b2.length);
  EXPECT_GT(b2.hits.size(), b1.hits.size());
  EXPECT_TRUE(b1.bound_holds && b2.bound_holds);
  // The spiral's m-line points where the goal direction runs into a wall are passed by: every
  // leave point is left towards the goal, so the next hit is elsewhere and closer to it.
  for (auto side : {FollowSide::left, FollowSide::right}) {
    const BugResult r = bug(s, BugAlgorithm::bug2, side);
    ASSERT_EQ(r.status, PathStatus::found);
    for (std::size_t i = 0; i + 1 < r.hits.size(); ++i) {
      EXPECT_NE(r.leaves[i], r.hits[i + 1]);
      EXPECT_LT((r.hits[i + 1] - r.trace.back()).norm(), (r.leaves[i] - r.trace.back()).norm());
    }
  }
}

TEST(Bug, GoalInsideAClosedRingIsReportedAndBothStop) {
  for (const char* text : {"bounds -2 -2 8 8\nobstacle ring 0 0 6 0 6 6 0 6\nhole ring 2 2 4 2 4 4 2 4\nstart -1 -1\ngoal 3 3\n",
                           "bounds -2 -2 8 8\nrect s 0 0 6 1\nrect e 5 1 1 5\nrect n 0 5 5 1\nrect w 0 1 1 4\nstart -1 -1\ngoal 3 3\n"}) {
    const Scene s = parse_scene(text);
    for (auto a : {BugAlgorithm::bug1, BugAlgorithm::bug2}) {
      for (auto side : {FollowSide::left, FollowSide::right}) {
        const BugResult r = bug(s, a, side);
        EXPECT_EQ(r.status, PathStatus::no_path);
        EXPECT_FALSE(r.reason.empty());
        EXPECT_TRUE(r.bound_holds) << r.length << " > " << r.bound;
        EXPECT_LE(r.length, 2 + 24 * 2 + 5);  // one loop (and Bug 1's way back) at most
      }
    }
  }
}

TEST(Bug, StartOnABoundary) {
  // On the square's left edge, goal to the right: blocked at once, so the start is the hit.
  const Scene s = parse_scene("bounds 0 0 10 10\nrect A 4 4 2 2\nstart 4 5\ngoal 9 5\n");
  const BugResult b2 = bug(s, BugAlgorithm::bug2);
  ASSERT_EQ(b2.status, PathStatus::found);
  EXPECT_EQ(b2.hits.front(), Point2(4, 5));
  EXPECT_DOUBLE_EQ(b2.length, 4 + 3);
  // On the right edge, facing away: straight to the goal.
  const BugResult free = run_bug(s, {Decimal(6), Decimal(5)}, {Decimal(9), Decimal(5)});
  EXPECT_TRUE(free.hits.empty());
  EXPECT_DOUBLE_EQ(free.length, 3.0);
  // Inside the obstacle, or beyond the bounds: statuses that say why, and no trace.
  const BugResult inside = run_bug(s, {Decimal(5), Decimal(5)}, {Decimal(9), Decimal(5)});
  EXPECT_EQ(inside.status, PathStatus::start_blocked);
  EXPECT_EQ(inside.reason, "start (5, 5) is inside obstacle 'A'");
  EXPECT_TRUE(inside.trace.empty());
  const BugResult beyond = run_bug(s, {Decimal(1), Decimal(1)}, {Decimal(11), Decimal(5)});
  EXPECT_EQ(beyond.status, PathStatus::goal_outside);
  EXPECT_EQ(beyond.reason, "goal (11, 5) is outside the bounds");
  // On the edge two squares share: free of both interiors, but inside their union.
  const Scene pair = parse_scene("bounds 0 0 10 10\nrect A 2 2 2 2\nrect B 4 2 2 2\n");
  const BugResult seam = run_bug(pair, {Decimal(4), Decimal(3)}, {Decimal(9), Decimal(9)});
  EXPECT_EQ(seam.status, PathStatus::start_blocked);
  EXPECT_NE(seam.reason.find("inside their union"), std::string::npos) << seam.reason;
}

// Random worlds: the trace stays in the closed free region and in bounds, the bounds hold, and
// "reached" agrees with whether the goal is reachable (same connected piece of the exact free
// region).
TEST(Bug, RandomWorldsKeepEveryProperty) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> where(0.2, 11.8), centre(2.0, 10.0);
  int runs = 0, reached = 0, unreachable = 0;
  const int worlds = test::trials(500);
  for (int world = 0; world < worlds; ++world) {
    Scene s;
    s.bounds = ExactBox2{{Decimal(0), Decimal(0)}, {Decimal(12), Decimal(12)}};
    const int count = 1 + world % 4;
    for (int i = 0; i < count; ++i) {
      s.obstacles.push_back({"O" + std::to_string(i), {test::random_star(rng, centre(rng), centre(rng), 5 + world % 9, 0.5, 3.0), {}}});
    }
    // A ring around the goal now and then, so some goals are unreachable.
    if (world % 10 == 0) {
      s.obstacles.push_back({"ring", {make_rectangle(Decimal(7), Decimal(7), Decimal(4), Decimal(4)),
                                      {make_rectangle(Decimal(8), Decimal(8), Decimal(2), Decimal(2))}}});
    }
    const Region free = [&] {
      std::vector<Region> each;
      for (const Obstacle& o : s.obstacles) each.push_back(Region(o.shape));
      return Region::box(*s.bounds).subtracted(Region::union_of(each));
    }();
    ExactPoint2 start{test::decimal(where(rng), 2), test::decimal(where(rng), 2)};
    ExactPoint2 goal{test::decimal(where(rng), 2), test::decimal(where(rng), 2)};
    if (world % 10 == 0) goal = {Decimal(9), Decimal(9)};
    for (auto a : {BugAlgorithm::bug1, BugAlgorithm::bug2}) {
      const BugResult r = run_bug(s, start, goal, {a, world % 2 ? FollowSide::left : FollowSide::right});
      if (r.status != PathStatus::found && r.status != PathStatus::no_path) {
        // Refused: the start or goal is inside an obstacle. That must be true.
        EXPECT_TRUE(r.status == PathStatus::start_blocked || r.status == PathStatus::goal_blocked) << world << " " << r.reason;
        EXPECT_NE(check_placement(s, r.status == PathStatus::start_blocked ? start : goal), PlacementProblem::none) << world;
        break;
      }
      ++runs;  // runs that were not refused
      EXPECT_TRUE(r.bound_holds) << world << ": " << r.length << " > " << r.bound;
      // A leave point is left towards the goal: the next hit is somewhere else, and closer.
      for (std::size_t i = 0; i + 1 < r.hits.size() && i < r.leaves.size(); ++i) {
        EXPECT_NE(r.leaves[i], r.hits[i + 1]) << world;
        const Point2 g = goal.approx();
        EXPECT_LT((r.hits[i + 1] - g).norm(), (r.leaves[i] - g).norm()) << world;
      }
      // Every trace point and segment midpoint lies in the closed free region.
      for (std::size_t i = 0; i < r.trace.size(); ++i) {
        for (const Point2& p : {r.trace[i], i + 1 < r.trace.size() ? (r.trace[i] + r.trace[i + 1]) / 2 : r.trace[i]}) {
          EXPECT_TRUE(p.x() >= -1e-9 && p.x() <= 12 + 1e-9 && p.y() >= -1e-9 && p.y() <= 12 + 1e-9) << world;
          const Decimal x = Decimal::from_double(p.x()), y = Decimal::from_double(p.y()), e = Decimal::parse("1e-7");
          EXPECT_GT(Region::box({{x - e, y - e}, {x + e, y + e}}).intersected(free).area(), 0.0) << world;
        }
      }
      // Reachability, independently: start and goal in the same piece of the free region.
      int start_piece = -1, goal_piece = -1, k = 0;
      for (const ApproxPolygon& piece : free.polygons()) {
        Scene probe;
        Polygon outer;
        for (const Point2& v : piece.outer) outer.vertices.push_back({Decimal::from_double(v.x()), Decimal::from_double(v.y())});
        probe.enclosures.push_back(outer);
        for (const auto& h : piece.holes) {
          Polygon hole;
          for (const Point2& v : h) hole.vertices.push_back({Decimal::from_double(v.x()), Decimal::from_double(v.y())});
          probe.obstacles.push_back({"h" + std::to_string(probe.obstacles.size()), {hole, {}}});
        }
        if (check_placement(probe, start) == PlacementProblem::none) start_piece = k;
        if (check_placement(probe, goal) == PlacementProblem::none) goal_piece = k;
        ++k;
      }
      const bool reachable = start_piece >= 0 && start_piece == goal_piece;
      EXPECT_EQ(r.status == PathStatus::found, reachable) << world << " " << r.reason;
      reached += r.status == PathStatus::found;
      unreachable += !reachable;
    }
  }
  EXPECT_GE(runs, worlds);
  EXPECT_GT(reached, worlds * 3 / 5);
  EXPECT_GT(unreachable, worlds / 25);
}

TEST(Bug, AGoalOnAnEdgeReachedFromInsideCountsAsACrossing) {
  // The m-line enters O6 at (10.6, 6) and ends at the goal on O6's long edge: it crosses O6's
  // boundary twice (in, and out at the goal), so n = 2 and Bug 2's bound covers going round.
  const Scene s = parse_scene(
      "bounds 0 0 12 12\nobstacle O5 8 2 9 2 8 6\nobstacle O6 9 4 11 6 9 6\n");
  const BugResult r = run_bug(s, {Decimal(11), Decimal(8)}, {Decimal::parse("10.5"), Decimal::parse("5.5")},
                              {BugAlgorithm::bug2, FollowSide::left});
  ASSERT_EQ(r.status, PathStatus::found) << r.reason;
  ASSERT_EQ(r.crossings.size(), 1u);
  EXPECT_EQ(r.crossings[0], 2);
  EXPECT_TRUE(r.bound_holds) << r.length << " > " << r.bound;
}

TEST(Bug, DoesNotSqueezeThroughAPinchPointWhereTheVisibilityGraphDoes) {
  // O6's corner (4, 5) lies on O5's edge: the free region's two parts meet only there. The
  // visibility graph passes through the point; Bug keeps to its free wedge and reports no path
  // (its guarantee is for boundaries that are simple curves: see docs/cspace-bug.md).
  const Scene s = parse_scene(
      "bounds 0 0 12 12\nrect O0 4 0 3 4\nobstacle O1 1 1 5 1 5 3 4 3 4 2 1 2\n"
      "obstacle O5 2 2 5 2 5 6 4 6 4 3 2 3\nobstacle O6 0 5 4 5 0 6\n");
  const ExactPoint2 start{Decimal(2), Decimal::parse("3.5")}, goal{Decimal::parse("9.5"), Decimal::parse("5.5")};
  const ShortestPath graph = VisibilityGraph(s).shortest_path(start, goal);
  ASSERT_EQ(graph.status, PathStatus::found);
  EXPECT_NE(std::find(graph.points.begin(), graph.points.end(), Point2(4, 5)), graph.points.end());
  for (BugAlgorithm a : {BugAlgorithm::bug1, BugAlgorithm::bug2}) {
    EXPECT_EQ(run_bug(s, start, goal, {a, FollowSide::left}).status, PathStatus::no_path);
  }
}

}  // namespace
}  // namespace cspace
