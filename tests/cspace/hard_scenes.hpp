// SPDX-License-Identifier: MIT
// Scene families that are hard for rotational sweeps (shared by the benchmarks and the tests):
// many long edges crossing every sweep ray (a comb, a spiral), and many vertices on one line.
#pragma once

#include <cspace/scene.hpp>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace cspace::test {

/// `vertices` / 4 long thin upright rectangles ("teeth") 0.25 wide and as tall as the row is
/// long, one unit apart: a ray from a tooth's corner at a shallow angle crosses most teeth, so
/// about n / 2 edges are active at once in a sweep.
inline Scene comb_scene(int vertices) {
  const int teeth = vertices / 4;
  Scene scene;
  for (int i = 0; i < teeth; ++i) {
    scene.obstacles.push_back({"T" + std::to_string(i),
                               {make_rectangle(Decimal(i), Decimal(0), Decimal::parse("0.25"), Decimal(teeth)), {}}});
  }
  scene.bounds = ExactBox2{{Decimal(-1), Decimal(-1)}, {Decimal(teeth + 1), Decimal(teeth + 1)}};
  scene.start = Placement{{Decimal::parse("-0.5"), Decimal::parse("-0.5")}, {}};
  scene.goal = Placement{{Decimal(teeth) + Decimal::parse("0.5"), Decimal(teeth) + Decimal::parse("0.5")}, {}};
  return scene;
}

/// One wall 0.2 thick along a square spiral (legs 1, 1, 2, 2, 3, 3, ... long, so the turns are
/// one unit apart) with `vertices` vertices: every ray from a point inside crosses every turn.
/// Start outside in a corner of the bounds, goal at the spiral's centre.
inline Scene spiral_scene(int vertices) {
  const int legs = vertices / 2 - 1;
  // The centre line: integer points, direction k = 0, 1, 2, 3 for east, north, west, south.
  const int dx[4] = {1, 0, -1, 0}, dy[4] = {0, 1, 0, -1};
  std::vector<std::pair<long, long>> line{{0, 0}};
  for (int j = 0; j < legs; ++j) {
    const long length = j / 2 + 1;
    line.emplace_back(line.back().first + dx[j % 4] * length, line.back().second + dy[j % 4] * length);
  }
  // Offsets ±0.1 along the left normals of the legs in and out of each point (for a left turn
  // of 90° the sum of the two normals points to the inner corner).
  auto offset = [&](int i, int sign) {
    long nx = 0, ny = 0;
    if (i > 0) nx += -dy[(i - 1) % 4], ny += dx[(i - 1) % 4];
    if (i < legs) nx += -dy[i % 4], ny += dx[i % 4];
    const Decimal tenth = Decimal::parse("0.1");
    return ExactPoint2{Decimal(line[static_cast<std::size_t>(i)].first) + Decimal(sign * nx) * tenth,
                       Decimal(line[static_cast<std::size_t>(i)].second) + Decimal(sign * ny) * tenth};
  };
  Polygon wall;
  for (int i = 0; i <= legs; ++i) wall.vertices.push_back(offset(i, 1));
  for (int i = legs; i >= 0; --i) wall.vertices.push_back(offset(i, -1));
  long reach = 1;
  for (const auto& [x, y] : line) reach = std::max({reach, std::labs(x) + 1, std::labs(y) + 1});
  Scene scene;
  scene.obstacles.push_back({"spiral", {wall, {}}});
  scene.bounds = ExactBox2{{Decimal(-reach), Decimal(-reach)}, {Decimal(reach), Decimal(reach)}};
  scene.start = Placement{{Decimal(-reach) + Decimal::parse("0.05"), Decimal(-reach) + Decimal::parse("0.05")}, {}};
  scene.goal = Placement{{Decimal::parse("0.5"), Decimal::parse("0.5")}, {}};
  return scene;
}

/// `vertices` / 4 unit squares on a square lattice two units apart, all aligned: every row and
/// column of corners is one line, so sweep rays pass through many vertices at once.
inline Scene lattice_scene(int vertices) {
  const int count = vertices / 4;
  int side = 1;
  while (side * side < count) ++side;
  Scene scene;
  for (int i = 0; i < count; ++i) {
    scene.obstacles.push_back(
        {"S" + std::to_string(i), {make_rectangle(Decimal(2 * (i % side) + 1), Decimal(2 * (i / side) + 1), Decimal(1), Decimal(1)), {}}});
  }
  scene.bounds = ExactBox2{{Decimal(0), Decimal(0)}, {Decimal(2 * side + 1), Decimal(2 * side + 1)}};
  scene.start = Placement{{Decimal::parse("0.5"), Decimal::parse("0.5")}, {}};
  scene.goal = Placement{{Decimal(2 * side) + Decimal::parse("0.5"), Decimal(2 * side) + Decimal::parse("0.5")}, {}};
  return scene;
}

}  // namespace cspace::test
