// SPDX-License-Identifier: MIT
// read -> write -> read gives back exactly what was read, in every format.
#include <cspace/scene_io.hpp>

#include <gtest/gtest.h>

#include <random>

namespace cspace {
namespace {

const std::string kData = CSPACE_DATA_DIR;

void expect_round_trip(const Scene& scene, SceneFormat format) {
  const std::string text = cspace::format(scene, format);
  const Scene again = parse(text, format);
  EXPECT_EQ(again, scene) << text;
  EXPECT_EQ(cspace::format(again, format), text);
}

TEST(RoundTrip, ShippedWorldsInEveryFormat) {
  for (const char* name : {"env1", "env2", "narrow-gap"}) {
    const Scene scene = read_scene_file(kData + "/" + name + ".scene");
    expect_round_trip(scene, SceneFormat::scene);
    expect_round_trip(parse_wkt(format_wkt(scene)), SceneFormat::wkt);
    expect_round_trip(parse_poly(format_poly(scene)), SceneFormat::poly);
  }
}

TEST(RoundTrip, EveryStatementAndAwkwardNumbers) {
  const Scene scene = parse_scene(
      "bounds -1e-7 -123456789012345678901234567890.5 1e100 7.25e2\n"
      "enclosure -1e-7 -1 1e3 -1 1e3 700\n"
      "obstacle A 0.1 0.2 0.30000000000000000000001 0.2 0.2 0.9\n"
      "obstacle B 10 10 20 10 20 20 10 20\n"
      "hole B 12 12 12 14 14 14\n"
      "rect C 50 50 0.003 4e1\n"
      "robot r -0.5 -0.25 0.5 -0.25 0.5 0.25 -0.5 0.25\n"
      "start 500 100 -12.5\n"
      "goal 900 300\n");
  expect_round_trip(scene, SceneFormat::scene);
  Scene without_holes = scene;
  without_holes.obstacles.erase(without_holes.obstacles.begin() + 1);
  expect_round_trip(parse_poly(format_poly(without_holes)), SceneFormat::poly);
  expect_round_trip(parse_wkt(format_wkt(scene)), SceneFormat::wkt);
  EXPECT_EQ(parse_wkt(format_wkt(scene)).obstacles[1].shape, scene.obstacles[1].shape);
}

TEST(RoundTrip, RandomScenesWithRandomDecimals) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<long> digits(-99999999, 99999999);
  std::uniform_int_distribution<int> scale(-9, 3);
  auto positive = [](const Decimal& d) { return (d.sign() < 0 ? -d : d) + Decimal::parse("1e-12"); };
  auto number = [&] {
    return Decimal::parse(std::to_string(digits(rng)) + "e" + std::to_string(scale(rng)));
  };
  for (int trial = 0; trial < 200; ++trial) {
    Scene scene;
    const int n = 1 + trial % 5;
    for (int k = 0; k < n; ++k) {
      // A right triangle with a random corner and positive legs is always valid.
      const Decimal x = number(), y = number();
      const Decimal leg_a = positive(number()), leg_b = positive(number());
      Polygon p{{{x, y}, {x + leg_a, y}, {x, y + leg_b}}};
      scene.obstacles.push_back({"T" + std::to_string(k), {p, {}}});
    }
    // Beyond every obstacle (|coordinates| < 1e11), so the start is free.
    scene.start = Placement{{Decimal::parse("1e12") + number(), number()}, number()};
    expect_round_trip(scene, SceneFormat::scene);
  }
}

TEST(RoundTrip, AtTheEdgeOfTheCoordinateRange) {
  // Coordinates of ±1e100 and rectangles spanning the whole range (width 2e100) read, write and
  // read back equal in every format that holds them; a rectangle whose corner would pass 1e100
  // is refused at its width, so no writer can put out a file its reader refuses.
  const Scene scene = parse_scene(
      "bounds -1e100 -1e100 1e100 1e100\n"
      "rect wide -1e100 0 2e100 1\n"
      "rect tall 5 -1e100 1 2e100\n"
      "obstacle tiny 1e-900 1e-900 2e-900 1e-900 1e-900 3e-900\n"
      "rect finest 3 3 1e-1000 1.0000000001\n"
      "obstacle edge 1e100 -1e100 9.999999999999999999e99 -1e100 1e100 -9e99\n"
      "start -1e100 -1e100\n"
      "goal 1e100 1e100\n");
  expect_round_trip(scene, SceneFormat::scene);
  expect_round_trip(parse_wkt(format_wkt(scene)), SceneFormat::wkt);
  expect_round_trip(parse_poly(format_poly(scene)), SceneFormat::poly);
  EXPECT_EQ(parse_wkt(format_wkt(scene)).obstacles[0].shape, scene.obstacles[0].shape);
  EXPECT_EQ(parse_poly(format_poly(scene)).enclosures[0].vertices[2], scene.bounds->max);
  try {
    parse_scene("rect R 9e99 0 9e99 1\n", "r.scene");
    ADD_FAILURE() << "accepted a corner at 1.8e100";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.column(), 15u);  // the width
    EXPECT_EQ(e.message(), "rectangle 'R' reaches x = 1.8e100, beyond the coordinate range ±1e100");
  }
  EXPECT_THROW(parse_scene("rect R 0 0 2.0000001e100 1\n"), ParseError);
  // At the fine end: a number whose last digit lies beyond 1e-1000 is refused, whatever its
  // text exponent, so the writers (which print 1e-1002 for it) never meet it.
  EXPECT_THROW(parse_scene("rect R 0 0 0.001e-999 1\n"), ParseError);
  EXPECT_THROW(parse_scene("rect R 0 0 1.5e-1000 1\n"), ParseError);
  EXPECT_NO_THROW(parse_scene("rect R 0 0 15e-1000 1\n"));
}

}  // namespace
}  // namespace cspace
