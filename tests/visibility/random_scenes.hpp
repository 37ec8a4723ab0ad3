// SPDX-License-Identifier: MIT
// Random scenes for the shortest-path engines' property tests (fixed seeds at the call sites).
#pragma once

#include <cspace/polygon.hpp>
#include <cspace/scene.hpp>

#include "cspace/random_polygons.hpp"

#include <cmath>
#include <random>
#include <string>

namespace cspace::test {

inline ExactPoint2 point(const char* x, const char* y) { return {Decimal::parse(x), Decimal::parse(y)}; }

// Random scenes with degeneracies: polygons on a coarse grid (collinear vertex runs), grids of
// squares, squares sharing vertices and edges, touching obstacles.
inline Scene random_scene(std::mt19937_64& rng, int kind) {
  Scene s;
  s.bounds = ExactBox2{point("0", "0"), point("12", "12")};
  std::uniform_int_distribution<int> cell(1, 9);
  auto add = [&](Polygon p) { s.obstacles.push_back({"O" + std::to_string(s.obstacles.size()), {std::move(p), {}}}); };
  auto square = [&](int x, int y, int w, int h) {
    add(make_rectangle(Decimal(x), Decimal(y), Decimal(w), Decimal(h)));
  };
  switch (kind % 4) {
    case 0: {  // star polygons snapped to a half-unit grid
      const int count = 1 + kind % 3;
      for (int i = 0; i < count; ++i) {
        std::uniform_real_distribution<double> c(3.0, 9.0);
        Polygon p = random_star(rng, c(rng), c(rng), 4 + kind % 5, 0.8, 2.5);
        bool ok = true;
        for (auto& v : p.vertices) {
          v.x = decimal(std::round(v.x.to_double() * 2) / 2, 1);
          v.y = decimal(std::round(v.y.to_double() * 2) / 2, 1);
        }
        ok = !find_defect(p);
        if (ok) add(p);
      }
      break;
    }
    case 1:  // a grid of unit squares with unit gaps: long collinear runs
      for (int x = 1; x < 11; x += 2) {
        for (int y = 1; y < 11; y += 2) {
          if ((x + y + kind) % 3 != 0) square(x, y, 1, 1);
        }
      }
      break;
    case 2:  // squares sharing corners and edges, merged by the union
      for (int i = 0; i < 6; ++i) {
        const int x = cell(rng), y = cell(rng);
        square(x, y, 1, 1);
        if (i % 2 == 0) square(x + 1, y + 1, 1, 1);  // shares a corner
        else square(x + 1, y, 1, 2);                 // shares an edge
      }
      break;
    default: {  // overlapping and touching rectangles of random sizes
      std::uniform_int_distribution<int> size(1, 3);
      for (int i = 0; i < 5; ++i) square(cell(rng), cell(rng), size(rng), size(rng));
      break;
    }
  }
  return s;
}

}  // namespace cspace::test
