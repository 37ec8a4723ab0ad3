// SPDX-License-Identifier: MIT
#include <cspace/minkowski.hpp>
#include <cspace/overlap.hpp>
#include <cspace/scene_io.hpp>

#include "random_polygons.hpp"

#include <gtest/gtest.h>

namespace cspace {
namespace {

const std::string kData = CSPACE_DATA_DIR;

Polygon robot_rect(const char* w, const char* h) {
  // Reference point at the centre, as data/robots/box.scene.
  const Decimal hw = Decimal::parse(w) * Decimal::parse("0.5");
  const Decimal hh = Decimal::parse(h) * Decimal::parse("0.5");
  return make_rectangle(-hw, -hh, Decimal::parse(w), Decimal::parse(h));
}

const PairOverlap* find_pair(const OverlapAnalysis& r, std::size_t a, std::size_t b) {
  for (const auto& p : r.pairs) {
    if (p.a == a && p.b == b) return &p;
  }
  return nullptr;
}

Contact gap_contact(const char* gap_right_x, const char* robot_width) {
  // Walls [0,1] x [0,5] and [X,X+1] x [0,5]: the gap is X - 1 wide.
  const Scene s = parse_scene(std::string("rect L 0 0 1 5\nrect R ") + gap_right_x + " 0 1 5\n");
  const OverlapAnalysis r = analyse_overlaps(s, robot_rect(robot_width, "0.1"));
  const PairOverlap* p = find_pair(r, 0, 1);
  return p ? p->cspace[0].contact : Contact::disjoint;
}

TEST(Overlap, AGapOfExactlyTheRobotWidthIsTouching) {
  EXPECT_EQ(gap_contact("1.3", "0.3"), Contact::touching);
  EXPECT_EQ(gap_contact("1.3000000000000000000001", "0.3"), Contact::disjoint);
  EXPECT_EQ(gap_contact("1.2999999999999999999999", "0.3"), Contact::overlapping);
  // Also when the width itself is a sum of decimals: 0.1 + 0.2.
  const Scene s = parse_scene("rect L 0 0 0.1 5\nrect R 0.4 0 1 5\n");  // gap 0.4 - 0.1 = 0.3
  const OverlapAnalysis r = analyse_overlaps(s, robot_rect("0.3", "0.1"));
  ASSERT_EQ(r.pairs.size(), 1u);
  EXPECT_EQ(r.pairs[0].cspace[0].contact, Contact::touching);
  EXPECT_TRUE(r.pairs[0].closed_passage(0));
  EXPECT_EQ(r.pairs[0].workspace.contact, Contact::disjoint);
}

TEST(Overlap, ShippedNarrowGapReportsItsClosedPassage) {
  const Scene s = read_scene_file(kData + "/narrow-gap.scene");
  const OverlapAnalysis r = analyse_overlaps(s, s.robot->shape);
  ASSERT_EQ(r.pairs.size(), 1u);
  const PairOverlap& p = r.pairs[0];
  EXPECT_EQ(s.obstacles[p.a].name, "left");
  EXPECT_EQ(s.obstacles[p.b].name, "right");
  EXPECT_EQ(p.workspace.contact, Contact::disjoint);
  EXPECT_EQ(p.cspace[0].contact, Contact::overlapping);
  // Q_left = [1.5, 4.5] x [1.75, 8.25], Q_right = [3.8, 6.8] x ...: overlap 0.7 x 6.5.
  EXPECT_NEAR(p.cspace[0].overlap_area, 0.7 * 6.5, 1e-12);
  EXPECT_TRUE(p.closed_passage(0));
}

TEST(Overlap, WriteUpEnvironmentsWithTheBoxRobot) {
  const Polygon box = read_scene_file(kData + "/robots/box.scene").robot->shape;
  // Environment 1: Q_A = [2.5,4.5] x [2.75,7.25], Q_B = [5.5,9.5] x [4.75,7.25]: disjoint.
  EXPECT_TRUE(analyse_overlaps(read_scene_file(kData + "/env1.scene"), box).pairs.empty());
  // Environment 2: A = (2,2,1,3), B = (5,5,3,3), C = (8,0,1,4). Q_B = [4.5,8.5] x [4.75,8.25]
  // and Q_C = [7.5,9.5] x [-0.25,4.25]: disjoint (gap 0.5 in y); everything else far apart.
  EXPECT_TRUE(analyse_overlaps(read_scene_file(kData + "/env2.scene"), box).pairs.empty());
  // Upright (90 degrees), Q_B = [4.75,8.25] x [4.5,8.5] and Q_C = [7.75,9.25] x [-0.5,4.5]:
  // they touch along y = 4.5 for x in [7.75, 8.25]: the passage closes with zero clearance.
  OverlapOptions upright;
  upright.thetas_degrees = {90.0};
  const OverlapAnalysis r = analyse_overlaps(read_scene_file(kData + "/env2.scene"), box, upright);
  ASSERT_EQ(r.pairs.size(), 1u);
  EXPECT_EQ(r.pairs[0].a, 1u);
  EXPECT_EQ(r.pairs[0].b, 2u);
  EXPECT_EQ(r.pairs[0].cspace[0].contact, Contact::touching);
}

TEST(Overlap, OrientationSweepFindsTheHeadingThatOpensAPassage) {
  // Walls 0.5 apart; a 1 x 0.1 stick passes upright, not lying down.
  const Scene s = parse_scene("rect L 0 0 1 5\nrect R 1.5 0 1 5\n");
  OverlapOptions sweep;
  sweep.thetas_degrees = {0.0, 45.0, 90.0, 135.0};
  const OverlapAnalysis r = analyse_overlaps(s, robot_rect("1", "0.1"), sweep);
  ASSERT_EQ(r.pairs.size(), 1u);
  const PairOverlap& p = r.pairs[0];
  EXPECT_TRUE(p.closed_passage(0));
  EXPECT_TRUE(p.closed_passage(1));   // at 45 degrees it is about 0.78 wide
  EXPECT_FALSE(p.closed_passage(2));  // upright: 0.1 wide
  EXPECT_TRUE(p.closed_passage(3));
  EXPECT_TRUE(p.opens_at_some_heading());
  // One rotation reported per heading, in order (their accuracy is tested in test_rotation.cpp
  // against MPFR).
  ASSERT_EQ(r.rotations.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(r.rotations[k].requested_degrees, sweep.thetas_degrees[k]);
}

TEST(Overlap, IntersectingObstaclesAlwaysHaveIntersectingCObstacles) {
  // A ∩ B ≠ ∅  ⇒  Q_A ∩ Q_B ≠ ∅, over random non-convex obstacles and robots.
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> where(0.0, 6.0);
  int intersecting = 0, closed_passages = 0;
  for (int trial = 0; trial < 500; ++trial) {
    Scene s;
    s.obstacles.push_back({"A", {test::random_star(rng, where(rng), where(rng), 4 + trial % 6, 0.5, 2.0), {}}});
    s.obstacles.push_back({"B", {test::random_star(rng, where(rng), where(rng), 3 + trial % 5, 0.5, 2.0), {}}});
    // Robots: some with the reference point off the body.
    const Polygon robot = test::random_star(rng, trial % 3 == 0 ? 1.0 : 0.0, 0.0, 3 + trial % 5, 0.1, 0.8);
    const OverlapAnalysis r = analyse_overlaps(s, robot);
    const Relation ws = relate(Region(s.obstacles[0].shape), Region(s.obstacles[1].shape));
    const PairOverlap* p = find_pair(r, 0, 1);
    if (ws.contact != Contact::disjoint) {
      ++intersecting;
      ASSERT_NE(p, nullptr) << trial;
      EXPECT_EQ(p->workspace.contact, ws.contact) << trial;
      EXPECT_NE(p->cspace[0].contact, Contact::disjoint) << trial;
      // Moreover the overlap of the C-obstacles is at least as large as the workspace one.
      EXPECT_GE(p->cspace[0].overlap_area, ws.overlap_area - 1e-9) << trial;
    } else if (p) {
      closed_passages += p->closed_passage(0);
    }
  }
  EXPECT_GT(intersecting, 100);
  EXPECT_GT(closed_passages, 20);
}

TEST(Overlap, BroadPhaseFindsEveryPairTheQuadraticLoopFinds) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> where(0.0, 20.0);
  Scene s;
  for (int i = 0; i < 60; ++i) {
    s.obstacles.push_back({"O" + std::to_string(i), {test::random_star(rng, where(rng), where(rng), 5, 0.3, 1.2), {}}});
  }
  const Polygon robot = robot_rect("1", "0.5");
  const OverlapAnalysis r = analyse_overlaps(s, robot);
  std::size_t expected = 0;
  for (std::size_t a = 0; a < s.obstacles.size(); ++a) {
    for (std::size_t b = a + 1; b < s.obstacles.size(); ++b) {
      const Contact ws = relate(Region(s.obstacles[a].shape), Region(s.obstacles[b].shape)).contact;
      const Contact cs = relate(cobstacle(s.obstacles[a].shape, robot), cobstacle(s.obstacles[b].shape, robot)).contact;
      const bool listed = find_pair(r, a, b) != nullptr;
      EXPECT_EQ(listed, ws != Contact::disjoint || cs != Contact::disjoint) << a << "," << b;
      expected += listed;
    }
  }
  EXPECT_EQ(r.pairs.size(), expected);
  EXPECT_LT(r.candidate_pairs, s.obstacles.size() * (s.obstacles.size() - 1) / 2);
}

}  // namespace
}  // namespace cspace
