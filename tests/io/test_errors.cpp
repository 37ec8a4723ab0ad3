// SPDX-License-Identifier: MIT
// Every kind of bad input gets its own message at its own position.
#include <cspace/error.hpp>
#include <cspace/scene_io.hpp>

#include <gtest/gtest.h>

#include <fstream>

namespace cspace {
namespace {

struct BadInput {
  const char* name;
  SceneFormat format;
  const char* text;
  std::size_t line;
  std::size_t column;
  const char* message;  // must appear in the message
};

std::ostream& operator<<(std::ostream& os, const BadInput& b) { return os << b.name; }

class BadInputTest : public testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, GetsItsOwnMessageAtItsPosition) {
  const BadInput& b = GetParam();
  try {
    parse(b.text, b.format, "in.txt");
    FAIL() << "accepted: " << b.text;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.path(), "in.txt");
    EXPECT_EQ(e.line(), b.line) << e.what();
    EXPECT_EQ(e.column(), b.column) << e.what();
    EXPECT_NE(e.message().find(b.message), std::string::npos) << e.what();
    const std::string prefix = "in.txt:" + std::to_string(b.line) + ":" +
                               std::to_string(b.column) + ": error: ";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

constexpr SceneFormat S = SceneFormat::scene;
constexpr SceneFormat P = SceneFormat::poly;
constexpr SceneFormat W = SceneFormat::wkt;

INSTANTIATE_TEST_SUITE_P(
    Scene, BadInputTest,
    testing::Values(
        BadInput{"empty_file", S, "", 1, 1, "file is empty"},
        BadInput{"only_whitespace", S, " \n\t\n", 1, 1, "file is empty"},
        BadInput{"only_comments", S, "# nothing\n# here\n", 2, 1, "file has no statements"},
        BadInput{"unknown_statement", S, "bounds 0 0 1 1\n  circle c 0 0 1\n", 2, 3,
                 "unknown statement 'circle'"},
        BadInput{"bounds_argument_count", S, "bounds 0 0 1\n", 1, 1,
                 "'bounds' takes 4 arguments (xmin ymin xmax ymax), got 3"},
        BadInput{"rect_argument_count", S, "rect A 0 0 1\n", 1, 1, "'rect' takes 5 arguments"},
        BadInput{"start_argument_count", S, "start 1\n", 1, 1, "'start' takes 2 or 3 arguments"},
        BadInput{"odd_coordinates", S, "obstacle A 0 0 1 0 1\n", 1, 20, "odd number (5)"},
        BadInput{"missing_name", S, "robot\n", 1, 1, "'robot' needs a name"},
        BadInput{"non_numeric", S, "rect A 0 zero 1 1\n", 1, 10, "'zero' is not a number"},
        BadInput{"nan", S, "rect A 0 0 nan 1\n", 1, 12, "'nan' is not a finite number"},
        BadInput{"infinity", S, "start -inf 0\n", 1, 7, "'-inf' is not a finite number"},
        BadInput{"too_large", S, "start 1e400 0\n", 1, 7, "beyond the double range"},
        BadInput{"beyond_coordinate_range", S, "rect A 0 1e308 1 1\n", 1, 10,
                 "'1e308' is too large: cspace takes numbers up to ±1e100"},
        BadInput{"rect_too_wide", S, "rect A 0 0 1e308 1\n", 1, 12,
                 "'1e308' is too large: a rectangle spans at most 2e100"},
        BadInput{"rect_corner_beyond_range", S, "rect R 0 9e99 1 9e99\n", 1, 17,
                 "rectangle 'R' reaches y = 1.8e100, beyond the coordinate range ±1e100"},
        BadInput{"name_control_byte", S, "rect b\x01 0 0 1 1\n", 1, 6,
                 "obstacle name 'b\\x01' has a control, space or invisible character at byte 2"},
        BadInput{"beyond_coordinate_range_wkt", W, "POLYGON ((0 0, -1.1e100 0, 1 1, 0 0))\n", 1, 16,
                 "'-1.1e100' is too large"},
        BadInput{"two_vertices", S, "obstacle A 0 0 1 1\n", 1, 10,
                 "polygon 'A' has 2 distinct vertices; a polygon needs at least 3"},
        BadInput{"repeated_vertices", S, "obstacle A 0 0 1 1 0 0 1 1\n", 1, 10,
                 "has 2 distinct vertices"},
        BadInput{"collinear", S, "obstacle A 0 0 1 1 2 2\n", 1, 10, "has zero area"},
        BadInput{"self_intersecting", S, "obstacle bow 0 0 2 2 2 0 0 2\n", 1, 14,
                 "polygon 'bow' is not simple: edge 1 (vertices 1-2) meets edge 3 (vertices 3-4)"},
        BadInput{"zero_width", S, "rect A 0 0 0 1\n", 1, 12, "width must be positive, got 0"},
        BadInput{"negative_height", S, "rect A 0 0 1 -2\n", 1, 14, "height must be positive, got -2"},
        BadInput{"duplicate_name", S, "rect A 0 0 1 1\nrect A 2 2 1 1\n", 2, 6,
                 "duplicate obstacle name 'A'; the first is on line 1"},
        BadInput{"bounds_x_inverted", S, "bounds 5 0 2 1\n", 1, 12,
                 "xmin 5 is not less than xmax 2"},
        BadInput{"bounds_y_equal", S, "bounds 0 1 2 1\n", 1, 14, "ymin 1 is not less than ymax 1"},
        BadInput{"second_start", S, "start 1 1\nstart 2 2\n", 2, 1,
                 "second 'start' statement; the first is on line 1"},
        BadInput{"second_bounds", S, "bounds 0 0 1 1\nbounds 0 0 2 2\n", 2, 1, "second 'bounds'"},
        BadInput{"start_in_obstacle", S, "rect A 0 0 2 2\nstart 1 1\n", 2, 7,
                 "start (1, 1) is inside obstacle 'A'"},
        BadInput{"goal_out_of_bounds", S, "bounds 0 0 10 10\ngoal 11 5\n", 2, 6,
                 "goal (11, 5) is outside the bounds"},
        BadInput{"hole_unknown_obstacle", S, "hole X 0 0 1 0 0 1\n", 1, 6,
                 "hole for unknown obstacle 'X'"},
        BadInput{"hole_outside", S, "rect A 0 0 1 1\nhole A 2 2 3 2 3 3\n", 2, 8,
                 "hole 1 is not strictly inside"},
        BadInput{"binary_garbage", S, "\x01\x02\xff\xfe garbage\n", 1, 1,
                 "unknown statement '\\x01\\x02\\xff\\xfe'"}));

INSTANTIATE_TEST_SUITE_P(
    Poly, BadInputTest,
    testing::Values(
        BadInput{"poly_empty", P, "\n", 1, 1, "file is empty"},
        BadInput{"poly_header", P, "poly 2\n", 1, 1, "expected the header 'polygon 1'"},
        BadInput{"poly_no_counts", P, "polygon 1\n", 1, 1, "expected the counts"},
        BadInput{"poly_bad_count", P, "polygon 1\n1 -1\n", 2, 3, "expected a count"},
        BadInput{"poly_fewer_lines", P, "polygon 1\n1 2\n4 0 0 9 0 9 9 0 9\n3 1 1 1 2 2 1\n", 4,
                 1, "announce 3 polygons, but the file has 2"},
        BadInput{"poly_more_lines", P, "polygon 1\n1 0\n4 0 0 9 0 9 9 0 9\n3 1 1 1 2 2 1\n", 4,
                 1, "more polygons than the counts on line 2 announce"},
        BadInput{"poly_vertex_count", P, "polygon 1\n1 0\n4 0 0 9 0 9 9\n", 3, 1,
                 "polygon count 4 needs 8 coordinates, the line has 6"},
        BadInput{"poly_self_intersecting", P, "polygon 1\n1 0\n4 0 0 2 2 2 0 0 2\n", 3, 3,
                 "is not simple"}));

INSTANTIATE_TEST_SUITE_P(
    Wkt, BadInputTest,
    testing::Values(
        BadInput{"wkt_empty", W, "", 1, 1, "file is empty"},
        BadInput{"wkt_unsupported", W, "POLYGON((0 0,1 0,0 1,0 0))\nLINESTRING(0 0,1 1)\n", 2, 1,
                 "unsupported WKT geometry 'LINESTRING'"},
        BadInput{"wkt_unbalanced", W, "POLYGON((0 0,1 0,0 1,0 0)\n", 1, 1, "unbalanced"},
        BadInput{"wkt_non_numeric", W, "POLYGON((0 0,1 x,0 1,0 0))", 1, 16, "'x' is not a number"},
        BadInput{"wkt_nan", W, "\nPOLYGON((0 0,1 0,nan 1,0 0))", 2, 18, "not a finite number"},
        BadInput{"wkt_bowtie", W, "POLYGON((0 0,2 2,2 0,0 2,0 0))", 1, 1,
                 "polygon P1 is not simple"},
        BadInput{"wkt_only_empty", W, "POLYGON EMPTY\n", 1, 1, "no POLYGON or MULTIPOLYGON"}));

TEST(FileErrors, MissingFileIsReportedAtOneOne) {
  try {
    read_scene_file("/nonexistent/world.scene");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/world.scene:1:1: error: cannot open file: No such file or directory");
  }
}

TEST(FileErrors, UnknownExtensionAndDirectory) {
  const std::string path = testing::TempDir() + "/cspace_world.txt";
  std::ofstream(path) << "rect A 0 0 1 1\n";
  EXPECT_THROW(read_scene_file(path), ParseError);
  EXPECT_EQ(read_scene_file(path, SceneFormat::scene).obstacles.size(), 1u);
  EXPECT_THROW(read_scene_file(testing::TempDir()), ParseError);
}

TEST(FileErrors, ErrorsAreAlsoCspaceErrors) {
  EXPECT_THROW(parse_scene("bogus\n"), Error);
  EXPECT_THROW(format_poly(parse_scene("rect A 0 0 1 1\n")), InvalidArgument);  // no bounds
}

}  // namespace
}  // namespace cspace
