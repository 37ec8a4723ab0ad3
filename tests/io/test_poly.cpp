// SPDX-License-Identifier: MIT
#include <cspace/scene_io.hpp>

#include <gtest/gtest.h>

namespace cspace {
namespace {

TEST(Poly, ReadsEnclosuresAndObstaclesInTheirDefinedOrientation) {
  // The second enclosure is written clockwise and the obstacle counter-clockwise: the reader
  // keeps enclosures counter-clockwise and obstacles clockwise.
  const Scene s = parse_poly(
      "polygon 1\n"
      "2 2\n"
      "4 0 0 10 0 10 10 0 10\n"
      "3 20 0 20 5 25 0\n"
      "4 1 1 1 2 2 2 2 1\n"
      "3 5 5 6 5 5 6\n");
  ASSERT_EQ(s.enclosures.size(), 2u);
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_TRUE(is_counterclockwise(s.enclosures[0]));
  EXPECT_TRUE(is_counterclockwise(s.enclosures[1]));
  EXPECT_FALSE(is_counterclockwise(s.obstacles[0].shape.outer));
  EXPECT_FALSE(is_counterclockwise(s.obstacles[1].shape.outer));
  EXPECT_EQ(s.obstacles[1].name, "O2");
  EXPECT_FALSE(s.bounds);
}

TEST(Poly, WritesBoundsAsTheEnclosure) {
  const Scene s = parse_scene("bounds 0 0 4 3\nrect A 1 1 1 1\n");
  EXPECT_EQ(format_poly(s), "polygon 1\n1 1\n4 0 0 4 0 4 3 0 3\n4 1 1 1 2 2 2 2 1\n");
}

}  // namespace
}  // namespace cspace
