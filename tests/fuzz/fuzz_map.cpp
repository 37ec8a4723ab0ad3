// SPDX-License-Identifier: MIT
// libFuzzer target: MovingAI .map and plain ASCII grids, then a search on what was read.
#include <cspace/error.hpp>
#include <cspace/grid.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const bool movingai : {true, false}) {
    try {
      const cspace::GridMap map = movingai ? cspace::GridMap::parse_movingai(text, "fuzz.map")
                                           : cspace::GridMap::parse_ascii(text, "fuzz.txt");
      if (static_cast<long>(map.width()) * map.height() > 1 << 20) continue;
      cspace::GridSearch search(map, cspace::GridMoves{});
      const cspace::Cell a{0, 0}, b{map.width() - 1, map.height() - 1};
      if (map.free(a.x, a.y) && map.free(b.x, b.y)) (void)search.search(a, b, cspace::Heuristic::parse("octile"));
    } catch (const cspace::Error&) {
    }
  }
  return 0;
}
