# SPDX-License-Identifier: MIT
find_package(GTest REQUIRED)
include(GoogleTest)

find_program(CSPACE_XMLLINT xmllint REQUIRED)
# The rotation test computes angles independently with MPFR (a CGAL dependency, so present).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CSPACE_TEST_MPFR REQUIRED IMPORTED_TARGET mpfr gmpxx)

add_executable(cspace_tests
  bug/test_bug.cpp
  collision/test_collision.cpp
  core/test_exact.cpp
  core/test_polygon.cpp
  core/test_scene.cpp
  degenerate/test_degenerate_scenes.cpp
  cspace/test_minkowski.cpp
  cspace/test_overlap.cpp
  cspace/test_region.cpp
  cspace/test_rotation.cpp
  grid/test_grid.cpp
  io/test_scene_reader.cpp
  io/test_errors.cpp
  io/test_wkt.cpp
  io/test_poly.cpp
  io/test_file.cpp
  io/test_round_trip.cpp
  svg/test_svg.cpp
  mesh/test_navigation_mesh.cpp
  visibility/test_visibility_graph.cpp
)
target_link_libraries(cspace_tests PRIVATE cspace::cspace GTest::gtest_main PkgConfig::CSPACE_TEST_MPFR)
target_include_directories(cspace_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(cspace_tests PRIVATE
  CSPACE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  CSPACE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  CSPACE_XMLLINT="${CSPACE_XMLLINT}")
cspace_set_warnings(cspace_tests)
gtest_discover_tests(cspace_tests DISCOVERY_TIMEOUT 60)

# Private modules on their own (the boundary, the Bug walker): linked against the library's
# objects, so they can reach what the shared library does not export.
add_executable(cspace_internal_tests
  internal/test_boundary.cpp
  internal/test_bug_walker.cpp
  internal/test_collision_oracle.cpp
  internal/test_node.cpp
  internal/test_rectilinear.cpp
  internal/test_rounding.cpp
  internal/test_visibility_oracle.cpp
)
target_link_libraries(cspace_internal_tests PRIVATE cspace_objects GTest::gtest_main)
target_include_directories(cspace_internal_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(cspace_internal_tests PRIVATE CSPACE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
cspace_set_warnings(cspace_internal_tests)
gtest_discover_tests(cspace_internal_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX internal.)

# The planning library (OMPL), on its own.
add_executable(cspace_planning_tests planning/test_planning.cpp)
target_link_libraries(cspace_planning_tests PRIVATE cspace::planning GTest::gtest_main)
target_compile_definitions(cspace_planning_tests PRIVATE CSPACE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  CSPACE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
cspace_set_warnings(cspace_planning_tests)
gtest_discover_tests(cspace_planning_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX planning. PROPERTIES TIMEOUT 1200)
add_executable(cspace_benchmark_tests planning/test_benchmark.cpp)
target_link_libraries(cspace_benchmark_tests PRIVATE cspace::planning GTest::gtest_main)
target_compile_definitions(cspace_benchmark_tests PRIVATE CSPACE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
cspace_set_warnings(cspace_benchmark_tests)
gtest_discover_tests(cspace_benchmark_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX planning. PROPERTIES TIMEOUT 1200)

if(CSPACE_BUILD_APPS)
  add_subdirectory(apps)
endif()
option(CSPACE_PACKAGE_TEST "Test find_package(cspace) from an installed copy" ON)
if(CSPACE_PACKAGE_TEST)
  add_subdirectory(package)
endif()
option(CSPACE_BUILD_FUZZERS "Build the libFuzzer targets (clang with -fsanitize=fuzzer-no-link)" OFF)
if(CSPACE_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
