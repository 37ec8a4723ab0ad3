// SPDX-License-Identifier: MIT
// A MovingAI grid as a polygon map: blocked cells as merged axis-aligned rectangles.
#include <cspace/grid.hpp>

#include <map>
#include <utility>

namespace cspace {

Scene polygon_map(const GridMap& map) {
  const int w = map.width(), h = map.height();
  Scene scene;
  scene.bounds = ExactBox2{ExactPoint2{Decimal(0), Decimal(0)}, ExactPoint2{Decimal(w), Decimal(h)}};
  // Runs of blocked cells that continue, unchanged, from one row to the next grow one rectangle
  // (first row, run) -> open rectangle. Rows run downwards, the plane's y upwards.
  std::map<std::pair<int, int>, int> open;  // run [x0, x1) -> first row
  auto close = [&](int x0, int x1, int first_row, int end_row) {
    const std::int64_t top = h - first_row, bottom = h - end_row;
    Obstacle o;
    o.name = "O" + std::to_string(scene.obstacles.size() + 1);
    o.shape.outer = make_rectangle(Decimal(x0), Decimal(bottom), Decimal(x1 - x0), Decimal(top - bottom));
    scene.obstacles.push_back(std::move(o));
  };
  for (int y = 0; y <= h; ++y) {
    std::map<std::pair<int, int>, int> next;
    for (int x = 0; y < h && x < w;) {
      if (map.free(x, y)) {
        ++x;
        continue;
      }
      int x1 = x;
      while (x1 < w && !map.free(x1, y)) ++x1;
      const auto it = open.find({x, x1});
      if (it != open.end()) {
        next.emplace(it->first, it->second);
        open.erase(it);
      } else {
        next.emplace(std::make_pair(x, x1), y);
      }
      x = x1;
    }
    for (const auto& [run, first] : open) close(run.first, run.second, first, y);
    open = std::move(next);
  }
  return scene;
}

ExactPoint2 cell_centre(const GridMap& map, const Cell& cell) {
  const Decimal half = Decimal::parse("0.5");
  return ExactPoint2{Decimal(cell.x) + half, Decimal(map.height() - cell.y - 1) + half};
}

}  // namespace cspace
