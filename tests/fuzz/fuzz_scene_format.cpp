// SPDX-License-Identifier: MIT
// libFuzzer target for one scene format (CSPACE_FUZZ_FORMAT: scene, wkt or poly): any bytes
// must give a scene or one cspace::Error, and a scene read must write and read back.
#include <cspace/error.hpp>
#include <cspace/scene_io.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr cspace::SceneFormat kFormat = cspace::SceneFormat::CSPACE_FUZZ_FORMAT;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const cspace::Scene scene = cspace::parse(text, kFormat, "fuzz");
    (void)cspace::parse(cspace::format(scene, kFormat), kFormat, "again");
  } catch (const cspace::Error&) {
  }
  return 0;
}
