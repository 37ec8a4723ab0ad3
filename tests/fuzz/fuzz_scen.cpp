// SPDX-License-Identifier: MIT
// libFuzzer target: MovingAI .scen files, and heuristic names from the first line.
#include <cspace/error.hpp>
#include <cspace/grid.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto scenarios = cspace::parse_scenarios(text, "fuzz.scen");
    if (!scenarios.empty() && scenarios.front().width <= 1024 && scenarios.front().height <= 1024) {
      cspace::check_scenarios(scenarios, cspace::GridMap(scenarios.front().width, scenarios.front().height),
                              "fuzz.scen", "fuzz.map");
    }
  } catch (const cspace::Error&) {
  }
  try {
    (void)cspace::Heuristic::parse(text.substr(0, text.find('\n')))(3, 4);
  } catch (const cspace::Error&) {
  }
  return 0;
}
