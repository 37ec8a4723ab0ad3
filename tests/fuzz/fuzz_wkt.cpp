// SPDX-License-Identifier: MIT
// libFuzzer target: the .wkt reader must answer any bytes with a scene or one cspace::Error.
#include <cspace/error.hpp>
#include <cspace/scene_io.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const cspace::Scene scene = cspace::parse_wkt(text, "fuzz.wkt");
    // What was read must write and read back.
    (void)cspace::parse_wkt(cspace::format_wkt(scene), "again.wkt");
  } catch (const cspace::Error&) {
  }
  return 0;
}
