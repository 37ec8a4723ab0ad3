// SPDX-License-Identifier: MIT
#include <cspace/collision.hpp>
#include <cspace/error.hpp>
#include <cspace/scene_io.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <thread>

namespace cspace {
namespace {

TEST(Collision, BoxBoxDistanceIsRightUnlikeLibccd) {
  // FCL issue 508: two unit boxes 4 apart (centre to centre) are 3 apart; libccd says 3.16.
  const CollisionWorld world(parse_scene("rect A -0.5 -0.5 1 1\n"));
  const Clearance c = world.clearance(CollisionRobot::box(1, 1), Pose2{{4, 0}, 0});
  EXPECT_NEAR(c.distance, 3.0, 1e-9);
  EXPECT_EQ(c.what, "A");
  ASSERT_TRUE(c.obstacle.has_value());
  EXPECT_EQ(*c.obstacle, 0u);
}

TEST(Collision, HitsNameTheObstacleAndTheBounds) {
  const CollisionWorld world(parse_scene("bounds 0 0 10 10\nrect A 3 3 1 4\nrect B 6 5 3 2\n"));
  const CollisionRobot box = CollisionRobot::box(1, 0.5);
  EXPECT_FALSE(world.collides(box, Pose2{{1, 1}, 0}).colliding);
  const CollisionHit a = world.collides(box, Pose2{{3.2, 5}, 0});
  EXPECT_TRUE(a.colliding);
  EXPECT_EQ(a.what, "A");
  const CollisionHit b = world.collides(box, Pose2{{7, 4.9}, 0});
  EXPECT_EQ(b.what, "B");
  // Beyond the bounds, however far: a collision with them, not an error.
  EXPECT_EQ(world.collides(box, Pose2{{0.2, 5}, 0}).what, "bounds");
  EXPECT_EQ(world.collides(box, Pose2{{1e6, 5}, 0}).what, "bounds");
  // Turned 90 degrees the 1 x 0.5 box is 0.5 wide: it fits at x = 2.7 beside A (which starts
  // at x = 3), but not unturned.
  EXPECT_FALSE(world.collides(box, Pose2{{2.7, 5}, M_PI / 2}).colliding);
  EXPECT_TRUE(world.collides(box, Pose2{{2.7, 5}, 0}).colliding);
  // Clearance: 0.5 sideways from A's left edge.
  EXPECT_NEAR(world.clearance(box, Pose2{{2, 5}, 0}).distance, 0.5, 1e-9);
  EXPECT_EQ(world.clearance(box, Pose2{{3.2, 5}, 0}).distance, 0.0);
}

TEST(Collision, NonConvexAndHoledObstaclesAreSplitIntoPieces) {
  // A U and a square with a hole: inside the U's gap and inside the hole are free.
  const Scene s = parse_scene(
      "obstacle U 0 0 6 0 6 6 4 6 4 2 2 2 2 6 0 6\n"
      "rect H 10 0 6 6\nhole H 11 1 15 1 15 5 11 5\n");
  const CollisionWorld world(s);
  EXPECT_GE(world.objects(), 4u);
  const CollisionRobot small = CollisionRobot::box(0.5, 0.5);
  EXPECT_FALSE(world.collides(small, Pose2{{3, 4}, 0}).colliding);   // in the U's gap
  EXPECT_TRUE(world.collides(small, Pose2{{1, 4}, 0}).colliding);    // in its left arm
  EXPECT_FALSE(world.collides(small, Pose2{{13, 3}, 0.3}).colliding);  // in the hole
  EXPECT_EQ(world.collides(small, Pose2{{10.5, 3}, 0}).what, "H");    // in the ring
  EXPECT_NEAR(world.clearance(small, Pose2{{13, 3}, 0}).distance, 1.75, 1e-9);
}

TEST(Collision, RobotsFromScenesAndBadSizes) {
  const Scene r = parse_scene("robot L 0 0 2 0 2 1 1 1 1 2 0 2\n");
  const CollisionRobot l = CollisionRobot::rigid(*r.robot);
  EXPECT_EQ(l.name(), "L");
  EXPECT_GE(l.pieces(), 2u);
  EXPECT_NEAR(l.radius(), std::sqrt(5.0), 1e-12);
  EXPECT_THROW(CollisionRobot::box(0, 1), InvalidArgument);
  EXPECT_THROW(CollisionRobot::box(1, NAN), InvalidArgument);
  EXPECT_THROW(CollisionRobot::rigid(Robot{"p", {}}), InvalidArgument);
}

TEST(Collision, BatchesAndThreadsAgreeWithSingleQueries) {
  const CollisionWorld world(read_scene_file(std::string(CSPACE_DATA_DIR) + "/env2.scene"));
  const CollisionRobot box = CollisionRobot::box(1, 0.5);
  std::vector<Pose2> poses;
  for (int i = 0; i < 2000; ++i) poses.push_back(Pose2{{std::fmod(0.05 * i, 10.0), std::fmod(0.0371 * i, 10.0)}, 0.01 * i});
  const std::vector<bool> batch = world.collides(box, poses);
  std::vector<bool> one;
  for (const Pose2& p : poses) one.push_back(world.collides(box, p).colliding);
  EXPECT_EQ(batch, one);
  // Two threads on one world, each writing its own bytes (not std::vector<bool>'s shared bits).
  std::vector<char> two(poses.size());
  std::thread a([&] { for (std::size_t i = 0; i < poses.size(); i += 2) two[i] = world.collides(box, poses[i]).colliding; });
  std::thread b([&] { for (std::size_t i = 1; i < poses.size(); i += 2) two[i] = world.collides(box, poses[i]).colliding; });
  a.join();
  b.join();
  EXPECT_EQ(std::vector<bool>(two.begin(), two.end()), one);
  std::size_t hits = 0;
  for (bool h : one) hits += h;
  EXPECT_GT(hits, 100u);
  EXPECT_LT(hits, poses.size() - 100);
}

TEST(Collision, ChainsHitObstaclesWallsAndThemselves) {
  const CollisionWorld world(parse_scene("bounds -5 -5 5 5\nrect W 2.5 -0.5 1 1\nrect T 0 2 3 1\n"));
  const CollisionRobot chain = CollisionRobot::chain({{1, 0}, {1, 0}, {1, 0}});
  EXPECT_TRUE(chain.is_chain());
  EXPECT_EQ(chain.links().size(), 3u);
  // Straight along +x from the origin: the third link reaches x = 3, into W.
  const CollisionHit w = world.collides(chain, ChainPose{{{0, 0}, 0}, {0, 0, 0}});
  EXPECT_TRUE(w.colliding);
  EXPECT_EQ(w.what, "W");
  // Straight along -x: free, 2 below T (width 0: a segment).
  const ChainPose left{{{0, 0}, M_PI}, {0, 0, 0}};
  EXPECT_FALSE(world.collides(chain, left).colliding);
  EXPECT_NEAR(world.clearance(chain, left).distance, 2.0, 1e-9);
  // Folded: link 2 turns back by 0.9 pi and link 3 again, so link 3 crosses link 1.
  const CollisionHit self = world.collides(chain, ChainPose{{{0, -2}, 0}, {0, 0.9 * M_PI, 0.9 * M_PI}});
  EXPECT_TRUE(self.colliding);
  EXPECT_EQ(self.what, "links 1 and 3");
  EXPECT_FALSE(self.obstacle.has_value());
  // Neighbours share a joint and never count: folded back exactly onto link 1.
  EXPECT_FALSE(world.collides(CollisionRobot::chain({{1, 0}, {1, 0}}), ChainPose{{{0, -2}, 0}, {0, M_PI}}).colliding);
  // Beyond the bounds.
  EXPECT_EQ(world.collides(chain, ChainPose{{{4, -4}, -M_PI / 2}, {0, 0, 0}}).what, "bounds");
  // A wide link is a box: 0.5 wide along y = 1.6 reaches y = 1.85, a 0.15 gap to T.
  const CollisionRobot wide = CollisionRobot::chain({{1, 0.5}});
  EXPECT_NEAR(world.clearance(wide, ChainPose{{{0.5, 1.6}, 0}, {0}}).distance, 0.15, 1e-9);
  EXPECT_TRUE(world.collides(wide, ChainPose{{{0.5, 1.8}, 0}, {0}}).colliding);
}

TEST(Collision, CertifiedMotionsCatchAWallTheDiscreteCheckStepsOver) {
  // A wall 0.001 thick; the discrete check at 1 % of the space's extent (0.1) steps from
  // x = 5.0 to 5.1 and never meets it; the certified check cannot miss it.
  const CollisionWorld world(parse_scene("bounds 0 0 10 10\nrect W 5.03 0 0.001 10\n"));
  const CollisionRobot tiny = CollisionRobot::box(0.001, 0.001);
  const Pose2 a{{1, 5}, 0}, b{{9, 5}, 0};
  const MotionResult discrete = world.motion_valid(tiny, a, b, MotionCheck::discrete, 0.01 * 10);
  const MotionResult certified = world.motion_valid(tiny, a, b, MotionCheck::certified);
  EXPECT_TRUE(discrete.valid);  // wrongly: the discrete check's known blind spot
  EXPECT_EQ(discrete.checks, 81u);
  EXPECT_FALSE(certified.valid);
  EXPECT_EQ(certified.hit.what, "W");
  // last_valid is the last state it found clear of the wall (planners add that state to their
  // graphs): before the wall, free, farther than 1e-9 from it.
  const Pose2 last{{a.position.x() + certified.last_valid * 8, 5}, 0};
  EXPECT_LT(last.position.x(), 5.0295);
  EXPECT_GT(world.clearance(tiny, last).distance, 1e-9);
  std::printf("thin wall: discrete %zu checks (missed it), certified %zu checks (caught it)\n", discrete.checks,
              certified.checks);
  // The same motion turning as it goes, and a chain swinging through it.
  EXPECT_FALSE(world.motion_valid(CollisionRobot::box(0.001, 0.2), a, Pose2{{9, 5}, 3.0}, MotionCheck::certified).valid);
  const CollisionRobot arm = CollisionRobot::chain({{1, 0}, {1, 0}});
  const ChainPose up{{{4, 5}, M_PI / 2}, {0, 0}}, right{{{4, 5}, 0}, {0, 0}};
  EXPECT_FALSE(world.motion_valid(arm, up, right, MotionCheck::certified).valid);  // its tip sweeps x up to 6
  EXPECT_TRUE(world.motion_valid(arm, up, ChainPose{{{4, 5}, M_PI}, {0, 0}}, MotionCheck::certified).valid);
  EXPECT_THROW(world.motion_valid(tiny, a, b, MotionCheck::discrete, 0.0), InvalidArgument);
}

TEST(Collision, CertifiedAndDiscreteAgreeOnTheWriteUpsWorlds) {
  // Motions between grid points of env1 and env2: the certified check never accepts a motion the
  // discrete one (at 0.1 % of the extent) rejects, and counts its checks.
  for (const char* name : {"env1", "env2"}) {
    const CollisionWorld world(read_scene_file(std::string(CSPACE_DATA_DIR) + "/" + name + ".scene"));
    const CollisionRobot box = CollisionRobot::box(1, 0.5);
    std::size_t discrete_checks = 0, certified_checks = 0, motions = 0, valid = 0;
    for (int i = 0; i < 40; ++i) {
      const Pose2 a{{1 + (i % 8), 1 + (i / 8) * 2}, 0.3 * i}, b{{9 - (i % 5) * 2, 9 - (i % 7)}, -0.2 * i};
      if (world.collides(box, a).colliding || world.collides(box, b).colliding) continue;
      const MotionResult d = world.motion_valid(box, a, b, MotionCheck::discrete, 0.01);
      const MotionResult c = world.motion_valid(box, a, b, MotionCheck::certified);
      if (!d.valid) {
        EXPECT_FALSE(c.valid) << name << " motion " << i;
      }
      ++motions;
      valid += c.valid;
      discrete_checks += d.checks;
      certified_checks += c.checks;
    }
    EXPECT_GT(motions, 10u);
    std::printf("%s: %zu motions (%zu valid), discrete (step 0.01) %zu checks, certified %zu checks\n", name, motions,
                valid, discrete_checks, certified_checks);
  }
}

TEST(Collision, ScenesCarryChainsAndTheyRoundTrip) {
  const std::string text =
      "bounds 0 0 10 10\nrect A 3 3 1 4\n"
      "chain arm 1 1 90\nlink 0.5 0\nlink 0.5 0.1\nlink 0.25 0\n"
      "chain-start 0 -45 10.5\nchain-goal -90 0 0\n";
  const Scene s = parse_scene(text, "arm.scene");
  ASSERT_TRUE(s.chain.has_value());
  EXPECT_EQ(s.chain->name, "arm");
  EXPECT_EQ(s.chain->lengths.size(), 3u);
  EXPECT_EQ(s.chain->widths[1], Decimal::parse("0.1"));
  EXPECT_EQ(s.chain->start_degrees[2], Decimal::parse("10.5"));
  EXPECT_EQ(parse_scene(format_scene(s)), s);
  EXPECT_NO_THROW(validate(s));
  auto error = [](const std::string& t) {
    try {
      parse_scene(t, "c.scene");
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("chain arm 0 0 0\n"), "c.scene:1:1: error: chain 'arm' has no 'link' statements");
  EXPECT_EQ(error("chain arm 0 0 0\nlink 1 -0.5\n"), "c.scene:2:8: error: link width must not be negative, got -0.5");
  EXPECT_EQ(error("chain arm 0 0 0\nlink 0 0\n"), "c.scene:2:6: error: link length must be positive, got 0");
  EXPECT_EQ(error("link 1 0\n"), "c.scene:1:1: error: 'link' before any 'chain' statement");
  EXPECT_EQ(error("chain arm 0 0 0\nlink 1 0\nlink 1 0\nchain-start 0\n"),
            "c.scene:4:1: error: chain 'arm' has 2 links but chain-start gives 1 angles");
  EXPECT_EQ(error("chain arm 0 0 0\nlink 1 nan\n"), "c.scene:2:8: error: 'nan' is not a finite number");
  EXPECT_EQ(error("chain arm 0 0\n"), "c.scene:1:1: error: 'chain' takes 4 arguments (chain NAME x y theta_degrees), got 3");
}

// The chain of a scene file, and its start or goal as a pose.
CollisionRobot chain_of(const SceneChain& c) {
  std::vector<ChainLink> links;
  for (std::size_t i = 0; i < c.lengths.size(); ++i) links.push_back({c.lengths[i].to_double(), c.widths[i].to_double()});
  return CollisionRobot::chain(links);
}
ChainPose pose_of(const SceneChain& c, const std::vector<Decimal>& degrees) {
  ChainPose p{{c.base.approx(), c.base_theta_degrees.to_double() * M_PI / 180}, {}};
  for (const Decimal& d : degrees) p.joints.push_back(d.to_double() * M_PI / 180);
  return p;
}

TEST(Collision, TheHornWorldsStartAndGoalAreFreeAndTheChannelIsTight) {
  for (int n : {10, 20}) {
    const Scene s = read_scene_file(std::string(CSPACE_DATA_DIR) + "/chain-horn-" + std::to_string(n) + ".scene");
    ASSERT_TRUE(s.chain.has_value());
    EXPECT_EQ(s.chain->lengths.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(s.obstacles.size(), static_cast<std::size_t>(2 * (n - 1)));
    const CollisionWorld world(s);
    const CollisionRobot chain = chain_of(*s.chain);
    EXPECT_FALSE(world.collides(chain, pose_of(*s.chain, s.chain->start_degrees)).colliding) << n;
    EXPECT_FALSE(world.collides(chain, pose_of(*s.chain, s.chain->goal_degrees)).colliding) << n;
    // Straight out to the right, the chain runs into the outer (lower) wall.
    ChainPose right = pose_of(*s.chain, s.chain->goal_degrees);
    right.joints[0] = 0;
    const CollisionHit hit = world.collides(chain, right);
    EXPECT_TRUE(hit.colliding) << n;
    EXPECT_EQ(hit.what.rfind("lower", 0), 0u) << hit.what;
  }
}

TEST(Collision, BadChainsAndPosesAreRefused) {
  EXPECT_THROW(CollisionRobot::chain({}), InvalidArgument);
  EXPECT_THROW(CollisionRobot::chain({{1, -0.1}}), InvalidArgument);
  EXPECT_THROW(CollisionRobot::chain({{1, NAN}}), InvalidArgument);
  EXPECT_THROW(CollisionRobot::chain({{0, 0}}), InvalidArgument);
  EXPECT_THROW(CollisionRobot::chain({{INFINITY, 0}}), InvalidArgument);
  const CollisionWorld world(parse_scene("rect A 0 0 1 1\n"));
  const CollisionRobot chain = CollisionRobot::chain({{1, 0}, {1, 0}});
  EXPECT_THROW(world.collides(chain, ChainPose{{{5, 5}, 0}, {0}}), InvalidArgument);
  EXPECT_THROW(world.collides(chain, ChainPose{{{5, 5}, 0}, {0, NAN}}), InvalidArgument);
  EXPECT_THROW(world.collides(chain, ChainPose{{{5, INFINITY}, 0}, {0, 0}}), InvalidArgument);
  EXPECT_THROW(world.collides(chain, Pose2{{5, 5}, 0}), InvalidArgument);
  EXPECT_THROW(world.collides(CollisionRobot::box(1, 1), ChainPose{{{5, 5}, 0}, {0}}), InvalidArgument);
  // Two links of 1e308: each finite, their sum not.
  EXPECT_THROW(CollisionRobot::chain({{1e308, 0}, {1e308, 0}}), InvalidArgument);
  // A resolution that would take more than 10^7 discrete states is an error, not a stall.
  const CollisionRobot box = CollisionRobot::box(0.1, 0.1);
  EXPECT_THROW(world.motion_valid(box, Pose2{{5, 5}, 0}, Pose2{{6, 5}, 0}, MotionCheck::discrete, 1e-9), InvalidArgument);
}

// A motion that grazes a wall: the certified walk's steps shrink with the clearance, so it
// refuses a motion that would take more than 10^5 steps (conservatively) instead of taking
// sweep / clearance steps (6e8 at a clearance of 1e-8, before). A motion that starts 1e-7 from
// the wall and moves away is walked (a few steps).
TEST(Collision, CertifiedMotionsGrazingAWallEndInBoundedSteps) {
  const CollisionWorld world(parse_scene("bounds -20 -20 20 20\nrect A 0 0 10 1\n"));
  const CollisionRobot link = CollisionRobot::chain({{1, 0}});
  const CollisionRobot box = CollisionRobot::box(1, 1);
  for (const double gap : {1e-3, 1e-6, 1e-8}) {
    const MotionResult c = world.motion_valid(link, ChainPose{{{2, 1 + gap}, 0}, {0}}, ChainPose{{{8, 1 + gap}, 0}, {0}},
                                              MotionCheck::certified);
    const MotionResult r = world.motion_valid(box, Pose2{{2, 1.5 + gap}, 0}, Pose2{{8, 1.5 + gap}, 0}, MotionCheck::certified);
    // 6 units swept: refused below a clearance of 6e-5, walked above it.
    EXPECT_EQ(c.valid, gap > 6e-5) << gap;
    EXPECT_EQ(r.valid, gap > 6e-5) << gap;
    EXPECT_LE(c.checks, 100002u);
    EXPECT_LE(r.checks, 100002u);
    if (!c.valid) {
      EXPECT_EQ(c.hit.what, "A");
      EXPECT_EQ(r.hit.what, "A");
    }
  }
  const MotionResult away = world.motion_valid(box, Pose2{{5, 1.5 + 1e-7}, 0}, Pose2{{5, 8}, 0}, MotionCheck::certified);
  EXPECT_TRUE(away.valid);
  EXPECT_LT(away.checks, 100u);
  const MotionResult back = world.motion_valid(box, Pose2{{5, 8}, 0}, Pose2{{5, 1.5 + 1e-7}, 0}, MotionCheck::certified);
  EXPECT_TRUE(back.valid);
  // Links that do not move still count when nearer than 1e-9: link 3 lies 5e-10 beside link 1.
  const CollisionRobot folded = CollisionRobot::chain({{1, 0}, {5e-10, 0}, {1, 0}});
  const ChainPose pose{{{-10, -10}, 0}, {0, M_PI / 2, M_PI / 2}};
  const MotionResult still = world.motion_valid(folded, pose, pose, MotionCheck::certified);
  EXPECT_FALSE(still.valid);
  EXPECT_EQ(still.hit.what, "links 1 and 3");
}

}  // namespace
}  // namespace cspace
