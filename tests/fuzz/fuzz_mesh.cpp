// SPDX-License-Identifier: MIT
// libFuzzer target: small ASCII grids as polygon maps (pinches, pockets, long walls), searched by
// the navigation mesh (with and without its line-of-sight walk) and by the visibility graph,
// both pinch models, on queries taken from the
// input's bytes. Any difference in status or length aborts (the graph is the oracle).
#include <cspace/error.hpp>
#include <cspace/grid.hpp>
#include <cspace/navigation_mesh.hpp>
#include <cspace/visibility_graph.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const cspace::GridMap map = cspace::GridMap::parse_ascii(text, "fuzz.txt");
    if (map.width() > 12 || map.height() > 12) return 0;
    const cspace::Scene scene = cspace::polygon_map(map);
    // Query points on a half-cell lattice (cell centres, corners, edge midpoints), from the bytes.
    std::vector<cspace::ExactPoint2> points;
    const cspace::Decimal half = cspace::Decimal::parse("0.5");
    for (std::size_t i = 0; i + 1 < size && points.size() < 8; i += 2) {
      const int x = data[i] % (2 * map.width() + 1), y = data[i + 1] % (2 * map.height() + 1);
      points.push_back({cspace::Decimal(x / 2) + (x % 2 ? half : cspace::Decimal(0)),
                        cspace::Decimal(y / 2) + (y % 2 ? half : cspace::Decimal(0))});
    }
    for (const cspace::Pinches pinches : {cspace::Pinches::open, cspace::Pinches::closed}) {
      // The mesh with its line-of-sight walk and without (the interval search on every query).
      const cspace::NavigationMesh mesh(scene, {{}, 0.0, pinches}), search_only(scene, {{}, 0.0, pinches, false});
      const cspace::VisibilityGraph graph(scene, {cspace::VisibilityMethod::sweep, {}, 0.0, 1, pinches});
      for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        const cspace::ShortestPath g = graph.shortest_path(points[i], points[i + 1]);
        for (const cspace::NavigationMesh* engine : {&mesh, &search_only}) {
          const cspace::ShortestPath m = engine->shortest_path(points[i], points[i + 1]);
          if (m.status != g.status) std::abort();
          if (g.status == cspace::PathStatus::found && std::fabs(m.length - g.length) > 1e-9 * g.length) std::abort();
        }
      }
    }
  } catch (const cspace::Error&) {
  }
  return 0;
}
