// SPDX-License-Identifier: MIT
// Rasterising a scene into a grid, exactly: a cell is blocked when it meets an obstacle's
// interior.
#include <cspace/error.hpp>
#include <cspace/grid.hpp>
#include <cspace/region.hpp>

#include <cmath>

namespace cspace {

GridMap GridMap::rasterize(const Scene& scene, const Decimal& cell_size) {
  if (!scene.bounds) throw InvalidArgument("rasterising needs the scene's bounds");
  if (cell_size.sign() <= 0) throw InvalidArgument("the cell size must be positive");
  const ExactBox2& b = *scene.bounds;
  const double columns = std::ceil(((b.max.x - b.min.x).to_double()) / cell_size.to_double());
  const double rows = std::ceil(((b.max.y - b.min.y).to_double()) / cell_size.to_double());
  if (!(columns * rows <= static_cast<double>(std::int64_t{1} << 28))) {
    throw InvalidArgument("cell size " + cell_size.to_string() + " gives more than 2^28 cells");
  }
  // Exact check of the rounding: columns * s must reach xmax and (columns - 1) * s must not.
  auto count = [&](const Decimal& span, double estimate) {
    auto n = static_cast<std::int64_t>(estimate);
    while (n > 1 && Decimal(n - 1) * cell_size >= span) --n;
    while (Decimal(n) * cell_size < span) ++n;
    return static_cast<int>(std::max<std::int64_t>(n, 1));
  };
  const int w = count(b.max.x - b.min.x, columns);
  const int h = count(b.max.y - b.min.y, rows);
  GridMap map(w, h);
  for (const Obstacle& o : scene.obstacles) {
    const Region obstacle(o.shape);
    const ExactBox2 box = bounding_box(o.shape.outer);
    // Cells whose closed square can meet the obstacle's bounding box.
    auto first = [&](const Decimal& lo, const Decimal& origin) {
      return static_cast<int>(std::floor(((lo - origin).to_double()) / cell_size.to_double())) - 1;
    };
    const int x0 = std::max(0, first(box.min.x, b.min.x));
    const int x1 = std::min(w - 1, first(box.max.x, b.min.x) + 2);
    const int y0 = std::max(0, first(b.max.y - box.max.y, Decimal(0)));
    const int y1 = std::min(h - 1, first(b.max.y - box.min.y, Decimal(0)) + 2);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        if (!map.free(x, y)) continue;
        const ExactBox2 cell{{b.min.x + Decimal(x) * cell_size, b.max.y - Decimal(y + 1) * cell_size},
                             {b.min.x + Decimal(x + 1) * cell_size, b.max.y - Decimal(y) * cell_size}};
        if (relate(Region::box(cell), obstacle).contact == Contact::overlapping) map.set_blocked(x, y, true);
      }
    }
  }
  return map;
}

}  // namespace cspace
