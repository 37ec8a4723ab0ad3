// SPDX-License-Identifier: MIT
#include <cspace/error.hpp>
#include <cspace/scene_io.hpp>

#include <gtest/gtest.h>

namespace cspace {
namespace {

const std::string kData = CSPACE_DATA_DIR;

TEST(SceneReader, ReadsTheWriteUpsFirstEnvironment) {
  const Scene s = read_scene_file(kData + "/env1.scene");
  ASSERT_TRUE(s.bounds);
  EXPECT_EQ(s.bounds->max, (ExactPoint2{Decimal(10), Decimal(10)}));
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.obstacles[0].name, "A");
  EXPECT_EQ(s.obstacles[0].shape.outer,
            make_rectangle(Decimal(3), Decimal(3), Decimal(1), Decimal(4)));
  EXPECT_EQ(s.obstacles[1].shape.outer,
            make_rectangle(Decimal(6), Decimal(5), Decimal(3), Decimal(2)));
  EXPECT_EQ(s.start->position, (ExactPoint2{Decimal(1), Decimal(1)}));
  EXPECT_EQ(s.goal->position, (ExactPoint2{Decimal(9), Decimal(9)}));
  EXPECT_FALSE(s.robot);
}

TEST(SceneReader, ReadsEveryShippedWorldAndRobot) {
  EXPECT_EQ(read_scene_file(kData + "/env2.scene").obstacles.size(), 3u);
  const Scene gap = read_scene_file(kData + "/narrow-gap.scene");
  EXPECT_EQ(gap.obstacles.size(), 2u);
  ASSERT_TRUE(gap.robot);
  EXPECT_EQ(gap.robot->shape.vertices.size(), 4u);
  EXPECT_TRUE(read_scene_file(kData + "/robots/point.scene").robot->is_point());
  EXPECT_EQ(read_scene_file(kData + "/robots/box.scene").robot->name, "box");
  EXPECT_EQ(read_scene_file(kData + "/robots/l-shape.scene").robot->shape.vertices.size(), 6u);
  // The full example of docs/file-formats.md.
  const Scene rooms = read_scene_file(kData + "/two-rooms.scene");
  EXPECT_EQ(rooms.obstacles.size(), 5u);
  EXPECT_EQ(rooms.find_obstacle("courtyard")->shape.holes.size(), 1u);
  EXPECT_EQ(rooms.goal->theta_degrees, Decimal(90));
}

TEST(SceneReader, ReadsEveryStatement) {
  const Scene s = parse_scene(
      "# comment line\n"
      "bounds -5 -5 5 5   # trailing comment\n"
      "enclosure -5 -5 5 -5 5 5 -5 5\n"
      "obstacle tri 0 0 1 0 0 1 0 0\n"  // closing vertex repeated: dropped
      "obstacle donut -4 -4 -1 -4 -1 -1 -4 -1\n"
      "hole donut -3 -3 -2 -3 -2 -2 -3 -2\n"
      "robot r 0 0 0.5 0 0 0.5\n"
      "start 4 4 45\n"
      "goal -2.5 -2.5\n");
  EXPECT_EQ(s.enclosures.size(), 1u);
  EXPECT_EQ(s.obstacles[0].shape.outer.vertices.size(), 3u);
  ASSERT_EQ(s.obstacles[1].shape.holes.size(), 1u);
  EXPECT_EQ(s.robot->shape.vertices[1].x, Decimal::parse("0.5"));
  EXPECT_EQ(s.start->theta_degrees, Decimal(45));
  EXPECT_EQ(s.goal->theta_degrees, Decimal(0));
  EXPECT_EQ(s.goal->position.x, Decimal::parse("-2.5"));  // inside the hole: free
}

TEST(SceneReader, AcceptsCrlfByteOrderMarkTabsAndTrailingSpace) {
  const Scene plain = parse_scene("bounds 0 0 10 10\nrect A 1 1 2 2\nstart 0 0\n");
  EXPECT_EQ(parse_scene("\xEF\xBB\xBF" "bounds 0 0 10 10\r\nrect A 1 1 2 2\r\nstart 0 0\r\n"), plain);
  EXPECT_EQ(parse_scene("\tbounds\t0 0  10 10   \n\n   \nrect A\t1 1 2 2 \t\nstart 0 0"), plain);
}

TEST(SceneReader, StartAndGoalMayComeBeforeTheObstaclesTheyAreCheckedAgainst) {
  EXPECT_THROW(parse_scene("start 2 2\nrect A 1 1 2 2\n"), ParseError);
  EXPECT_NO_THROW(parse_scene("start 1 1\nrect A 1 1 2 2\n"));  // on a corner: allowed
}

}  // namespace
}  // namespace cspace
