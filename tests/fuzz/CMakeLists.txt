# SPDX-License-Identifier: MIT
# libFuzzer targets (clang only; the whole build carries -fsanitize=fuzzer-no-link, see
# scripts/test --sanitize and scripts/fuzz).
foreach(format scene wkt poly)
  add_executable(fuzz_${format} fuzz_scene_format.cpp)
  target_compile_definitions(fuzz_${format} PRIVATE CSPACE_FUZZ_FORMAT=${format})
endforeach()
add_executable(fuzz_map fuzz_map.cpp)
add_executable(fuzz_scen fuzz_scen.cpp)
add_executable(fuzz_mesh fuzz_mesh.cpp)
foreach(target fuzz_scene fuzz_wkt fuzz_poly fuzz_map fuzz_scen fuzz_mesh)
  target_link_libraries(${target} PRIVATE cspace::cspace)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
