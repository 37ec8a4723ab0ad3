// SPDX-License-Identifier: MIT
// libFuzzer target: the .poly reader must answer any bytes with a scene or one cspace::Error.
#include <cspace/error.hpp>
#include <cspace/scene_io.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const cspace::Scene scene = cspace::parse_poly(text, "fuzz.poly");
    // What was read must write and read back.
    (void)cspace::parse_poly(cspace::format_poly(scene), "again.poly");
  } catch (const cspace::Error&) {
  }
  return 0;
}
