// SPDX-License-Identifier: MIT
// Degenerate scenes (tests/data/degenerate/) through overlap analysis, visibility graphs and
// Bug: no exception, and the answers agree with each other: every construction of the graph
// gives one length, Bug reaches the goal exactly when the graph has a path and never travels
// less than the shortest path, and A ∩ B ≠ ∅ implies Q_A ∩ Q_B ≠ ∅. Invalid degenerate input
// gets an error naming the polygon and pointing at the vertex.
#include <cspace/bug.hpp>
#include <cspace/error.hpp>
#include <cspace/overlap.hpp>
#include <cspace/scene_io.hpp>
#include <cspace/visibility_graph.hpp>

#include <gtest/gtest.h>

#include <string>

namespace cspace {
namespace {

struct DegenerateCase {
  const char* name;
  bool reachable;             // start and goal in one piece of the free region
  std::size_t meeting_pairs;  // obstacle pairs that touch or overlap in the workspace (counted by hand)
};

// The pairs, from the files: shared-edges: A-B share x = 3, C lies on both (3); pinch: A and B
// meet at (2, 2); checkerboard: C touches each of A, B, D, E at a corner (4); island-in-hole:
// the island's vertex (6, 3) is on the hole's edge; collinear-robot: A and B meet at (4, 4);
// hit-at-pinch: A and B share (5, 5); the rest are apart.
const DegenerateCase kCases[] = {
    {"collinear-runs", true, 0}, {"shared-edges", true, 3},    {"pinch", true, 1},
    {"checkerboard", true, 4},   {"start-at-vertex", true, 0}, {"on-edges", true, 0},
    {"slivers", true, 0},        {"island-in-hole", false, 1}, {"collinear-robot", true, 1},
    {"hit-at-pinch", true, 1},
};

Scene load(const DegenerateCase& c) {
  return read_scene_file(std::string(CSPACE_TEST_DATA_DIR) + "/degenerate/" + c.name + ".scene");
}

// A box robot, or the scene's own robot.
Polygon robot_of(const Scene& s) {
  if (s.robot && !s.robot->is_point()) return s.robot->shape;
  const Decimal h = Decimal::parse("0.25");
  return make_rectangle(-h, -h, h + h, h + h);
}

class Degenerate : public ::testing::TestWithParam<DegenerateCase> {};

TEST_P(Degenerate, OverlapAnalysisKeepsItsProperty) {
  const Scene s = load(GetParam());
  // For a point robot the C-obstacles are the obstacles: the pairs listed are the meeting ones.
  const OverlapAnalysis point = analyse_overlaps(s, Polygon{}, {{0.0, 90.0}});
  EXPECT_EQ(point.pairs.size(), GetParam().meeting_pairs);
  for (const PairOverlap& p : point.pairs) EXPECT_NE(p.workspace.contact, Contact::disjoint) << p.a << "-" << p.b;
  for (const Polygon& robot : {Polygon{}, robot_of(s)}) {
    const OverlapAnalysis a = analyse_overlaps(s, robot, {{0.0, 90.0}});
    EXPECT_GE(a.pairs.size(), GetParam().meeting_pairs);
    for (const PairOverlap& p : a.pairs) {
      if (p.workspace.contact == Contact::disjoint) continue;
      for (const Relation& q : p.cspace) EXPECT_NE(q.contact, Contact::disjoint) << p.a << "-" << p.b;
    }
  }
}

TEST_P(Degenerate, VisibilityGraphsAgree) {
  const Scene s = load(GetParam());
  for (const std::optional<Polygon>& robot : {std::optional<Polygon>{}, std::optional<Polygon>{robot_of(s)}}) {
    double length = -1;
    bool found = false;
    for (VisibilityMethod m : {VisibilityMethod::naive, VisibilityMethod::sweep, VisibilityMethod::reduced}) {
      const VisibilityGraph g(s, {m, robot, 0.0});
      if (robot) {
        // In C-space the scene's start or goal may be blocked: a status naming it, not a crash.
        const ShortestPath probe = g.shortest_path(s.start->position, s.goal->position);
        if (probe.status == PathStatus::start_blocked || probe.status == PathStatus::goal_blocked) {
          EXPECT_TRUE(probe.obstacle.has_value()) << probe.reason;
          EXPECT_NE(probe.reason.find("C-obstacle"), std::string::npos) << probe.reason;
          continue;
        }
      }
      const ShortestPath d = g.shortest_path(s.start->position, s.goal->position, SearchAlgorithm::dijkstra);
      const ShortestPath a = g.shortest_path(s.start->position, s.goal->position, SearchAlgorithm::astar);
      ASSERT_EQ(d.status, a.status);
      EXPECT_NEAR(d.length, a.length, 1e-9);
      if (length < 0) {
        length = d.length;
        found = d.status == PathStatus::found;
      }
      EXPECT_EQ(d.status == PathStatus::found, found) << static_cast<int>(m);
      EXPECT_NEAR(d.length, length, 1e-9) << static_cast<int>(m);
      // Consecutive path points are distinct (a start at a vertex is not listed twice).
      for (std::size_t i = 1; i < d.points.size(); ++i) EXPECT_NE(d.points[i], d.points[i - 1]) << i;
    }
    if (!robot) {
      EXPECT_EQ(found, GetParam().reachable);
    }
  }
}

TEST_P(Degenerate, BugReachesExactlyWhenAPathExists) {
  const Scene s = load(GetParam());
  const VisibilityGraph g(s);
  const ShortestPath shortest = g.shortest_path(s.start->position, s.goal->position);
  for (BugAlgorithm alg : {BugAlgorithm::bug1, BugAlgorithm::bug2}) {
    for (FollowSide side : {FollowSide::left, FollowSide::right}) {
      const BugResult r = run_bug(s, s.start->position, s.goal->position, {alg, side});
      const std::string what = std::string(alg == BugAlgorithm::bug1 ? "bug1" : "bug2") +
                               (side == FollowSide::left ? " left" : " right") + ": " + r.reason;
      EXPECT_EQ(r.status == PathStatus::found, GetParam().reachable) << what;
      EXPECT_TRUE(r.bound_holds) << what;
      if (r.status == PathStatus::found) {
        EXPECT_GE(r.length, shortest.length - 1e-9) << what;
        // Bug 1 goes once round every obstacle it meets (obstacles meeting at a vertex are one).
        double perimeters = 0;
        for (double p : r.perimeters) perimeters += p;
        if (alg == BugAlgorithm::bug1) {
          EXPECT_GE(r.length, perimeters - 1e-9) << what;
        }
        EXPECT_EQ(r.trace.back(), s.goal->position.approx()) << what;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Degenerate, ::testing::ValuesIn(kCases),
                         [](const auto& param_info) {
                           std::string n = param_info.param.name;
                           for (char& ch : n) ch = ch == '-' ? '_' : ch;
                           return n;
                         });

struct InvalidCase {
  const char* text;
  std::size_t line, column;
  const char* message;
};

TEST(Degenerate, InvalidInputNamesPolygonAndVertex) {
  const InvalidCase cases[] = {
      {"bounds 0 0 10 10\nobstacle A 1 1 2 1 2 1 2 2\n", 2, 20, "polygon 'A' repeats vertex 2 as vertex 3"},
      {"bounds 0 0 10 10\nobstacle S 1 1 3 1 2 1\n", 2, 10, "polygon 'S' has zero area: all vertices on one line"},
      {"bounds 0 0 10 10\nobstacle P 0 0 2 0 1 1 2 2 0 2 1 1\n", 2, 16,
       "polygon 'P' is not simple: edge 2 (vertices 2-3) meets edge 5 (vertices 5-6)"},
      {"bounds 0 0 10 10\nobstacle F 0 0 4 0 4 1 2 0 1 2\n", 2, 12, "polygon 'F' is not simple"},
      {"bounds 0 0 10 10\nobstacle O 1 1 5 1 5 5 1 5\nhole O 1 1 2 3 3 2\n", 3, 8,
       "polygon 'O' hole 1 is not strictly inside the outer boundary"},
      {"robot R 0 0 1 0 1 0 0 1\n", 1, 17, "polygon 'R' repeats vertex 2 as vertex 3"},
  };
  for (const InvalidCase& c : cases) {
    try {
      parse_scene(c.text, "degenerate.scene");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const ParseError& e) {
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_EQ(e.column(), c.column) << e.what();
      EXPECT_EQ(e.message().rfind(c.message, 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace cspace
