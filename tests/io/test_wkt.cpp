// SPDX-License-Identifier: MIT
#include <cspace/scene_io.hpp>

#include <gtest/gtest.h>

namespace cspace {
namespace {

TEST(Wkt, ReadsPolygonsWithHolesAndMultiPolygonsExactly) {
  const Scene s = parse_wkt(
      "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 2 4, 4 4, 4 2, 2 2))\n"
      "multipolygon (((20 0, 21 0, 20 1, 20 0)), ((30 0, 30.1 0, 30 0.2, 30 0)))\n"
      "POLYGON EMPTY\n");
  ASSERT_EQ(s.obstacles.size(), 3u);
  EXPECT_EQ(s.obstacles[0].name, "P1");
  EXPECT_EQ(s.obstacles[0].shape.outer.vertices.size(), 4u);  // closing vertex dropped
  ASSERT_EQ(s.obstacles[0].shape.holes.size(), 1u);
  EXPECT_EQ(s.obstacles[0].shape.holes[0].vertices[1].y, Decimal(4));
  EXPECT_EQ(s.obstacles[2].name, "P3");
  // Exact, not rounded through double: 30 + 0.1 stays 30.1.
  EXPECT_EQ(s.obstacles[2].shape.outer.vertices[1].x, Decimal(30) + Decimal::parse("0.1"));
}

TEST(Wkt, GeometriesMaySpanLinesAndShareThem) {
  const Scene s = parse_wkt("POLYGON((0 0,\n 1 0,\n 0 1, 0 0)) POLYGON((5 5,6 5,5 6,5 5))");
  EXPECT_EQ(s.obstacles.size(), 2u);
}

TEST(Wkt, ErrorPositionPointsIntoTheRightLine) {
  try {
    parse_wkt("POLYGON((0 0,1 0,0 1,0 0))\nPOLYGON((0 0,\n1 0,\n0 1e,0 0))\n", "x.wkt");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 4u) << e.what();
    EXPECT_EQ(e.column(), 3u) << e.what();
    EXPECT_NE(e.message().find("'1e' is not a number"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cspace
