# SPDX-License-Identifier: MIT
# libFuzzer targets (clang only; the whole build carries -fsanitize=fuzzer-no-link, see
# scripts/test --sanitize and scripts/fuzz).
foreach(reader scene wkt poly map scen)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  target_link_libraries(fuzz_${reader} PRIVATE cspace::cspace)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
endforeach()
