// SPDX-License-Identifier: MIT
#include <cspace/error.hpp>
#include <cspace/scene.hpp>
#include <cspace/scene_io.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace cspace {
namespace {

ExactPoint2 at(const char* x, const char* y) { return {Decimal::parse(x), Decimal::parse(y)}; }

TEST(Scene, PlacementIsCheckedExactlyAgainstBoundsEnclosuresAndObstacles) {
  const Scene s = parse_scene(
      "bounds 0 0 10 10\n"
      "obstacle ring 1 1 9 1 9 9 1 9\n"
      "hole ring 2 2 8 2 8 8 2 8\n");
  std::size_t index = 99;
  EXPECT_EQ(check_placement(s, at("0.5", "0.5")), PlacementProblem::none);
  EXPECT_EQ(check_placement(s, at("1", "5")), PlacementProblem::none);  // on the boundary
  EXPECT_EQ(check_placement(s, at("1.5", "5"), &index), PlacementProblem::inside_obstacle);
  EXPECT_EQ(index, 0u);
  EXPECT_EQ(check_placement(s, at("5", "5")), PlacementProblem::none);  // in the hole
  EXPECT_EQ(check_placement(s, at("2", "5")), PlacementProblem::none);  // on the hole's edge
  EXPECT_EQ(check_placement(s, at("10.000001", "5")), PlacementProblem::outside_bounds);
  const Scene e = parse_scene("enclosure 0 0 4 0 0 4\n");
  EXPECT_EQ(check_placement(e, at("2", "2")), PlacementProblem::none);
  EXPECT_EQ(check_placement(e, at("2.5", "2")), PlacementProblem::outside_enclosures);
}

TEST(Scene, ValidateChecksScenesBuiltInCode) {
  Scene s = parse_scene("bounds 0 0 10 10\nrect A 1 1 2 2\nstart 0 0\n");
  EXPECT_NO_THROW(validate(s));
  Scene dup = s;
  dup.obstacles.push_back(dup.obstacles.front());
  EXPECT_THROW(validate(dup), InvalidArgument);
  Scene blocked = s;
  blocked.start->position = at("2", "2");
  EXPECT_THROW(validate(blocked), InvalidArgument);
  Scene bad_name = s;
  bad_name.obstacles[0].name = "two words";
  EXPECT_THROW(validate(bad_name), InvalidArgument);
  Scene bad_bounds = s;
  bad_bounds.bounds->max.x = Decimal(0);
  EXPECT_THROW(validate(bad_bounds), InvalidArgument);
  auto message = [](const Scene& scene) {
    try {
      validate(scene);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  Scene far_start = s;
  far_start.bounds.reset();
  far_start.start->position = at("1.0000000001e100", "0");
  EXPECT_EQ(message(far_start), "1.0000000001e100 is too large: cspace takes coordinates up to ±1e100");
  Scene far_bounds = s;
  far_bounds.bounds->min.y = Decimal::parse("-1e308");
  EXPECT_EQ(message(far_bounds), "-1e308 is too large: cspace takes coordinates up to ±1e100");
  Scene bad_robot = s;
  bad_robot.robot = Robot{"r", Polygon{{at("0", "0"), at("1", "1"), at("2", "2")}}};
  EXPECT_THROW(validate(bad_robot), InvalidArgument);
}

TEST(Scene, ExtentAndPoses) {
  const Scene s = parse_scene("rect A 1 2 3 4\nstart 0 0 90\n");
  const Box2 box = extent(s);
  EXPECT_EQ(box.min, Point2(0, 0));
  EXPECT_EQ(box.max, Point2(4, 6));
  EXPECT_NEAR(s.start->to_pose().theta, M_PI / 2, 1e-15);
  EXPECT_EQ(extent(Scene{}).max, Point2(1, 1));
  EXPECT_NE(s.find_obstacle("A"), nullptr);
  EXPECT_EQ(s.find_obstacle("B"), nullptr);
}

TEST(Scene, ReadersAndValidateRefuseTheSameNamesWithTheSameWords) {
  // (name, what is wrong with it): control bytes, bytes that are not UTF-8, overlong and
  // surrogate encodings, Unicode spaces; good non-ASCII names pass both.
  const std::pair<std::string, std::string> bad[] = {
      {"bad\x01name", "has a control, space or invisible character at byte 4"},
      {"del\x7f", "has a control, space or invisible character at byte 4"},
      {"caf\xe9", "is not valid UTF-8 at byte 4"},
      {"over\xc0\xaf", "is not valid UTF-8 at byte 5"},
      {"sur\xed\xa0\x80", "is not valid UTF-8 at byte 4"},
      {"cut\xe6\x97", "is not valid UTF-8 at byte 4"},
      {"c1\xc2\x85", "has a control, space or invisible character at byte 3"},
      {"nbsp\xc2\xa0x", "has a control, space or invisible character at byte 5"},
      {"wide\xe3\x80\x80space", "has a control, space or invisible character at byte 5"},  // U+3000
      {"zero\xe2\x80\x8bwidth", "has a control, space or invisible character at byte 5"},  // U+200B
      {"bom\xef\xbb\xbfin", "has a control, space or invisible character at byte 4"},      // U+FEFF
  };
  for (const auto& [name, problem] : bad) {
    std::string from_reader;
    try {
      parse_scene("rect " + name + " 0 0 1 1\n", "n.scene");
    } catch (const ParseError& e) {
      from_reader = e.message();
      EXPECT_EQ(e.column(), 6u) << name;
    }
    EXPECT_NE(from_reader.find(problem), std::string::npos) << name << ": " << from_reader;
    Scene s;
    s.obstacles.push_back({name, {make_rectangle(Decimal(0), Decimal(0), Decimal(1), Decimal(1)), {}}});
    std::string from_validate;
    try {
      validate(s);
    } catch (const InvalidArgument& e) {
      from_validate = e.what();
    }
    EXPECT_EQ(from_validate, from_reader) << name;
    // The robot's name takes the same rules.
    EXPECT_THROW(parse_scene("robot " + name + "\n"), ParseError) << name;
  }
  for (const char* good : {"Hindernis-\xc3\xa4", "\xe9\x9a\x9c\xe5\xae\xb3", "\xf0\x9f\x9a\xa7", "a&b<c>"}) {
    const Scene s = parse_scene(std::string("rect ") + good + " 0 0 1 1\n");
    EXPECT_EQ(s.obstacles[0].name, good);
    EXPECT_NO_THROW(validate(s));
  }
}

}  // namespace
}  // namespace cspace
