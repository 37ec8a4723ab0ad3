# SPDX-License-Identifier: MIT
# Google Benchmark programs; results are recorded in docs/performance.md.
find_package(benchmark REQUIRED)

add_executable(bench_overlap bench_overlap.cpp)
target_link_libraries(bench_overlap PRIVATE cspace::cspace benchmark::benchmark)
target_include_directories(bench_overlap PRIVATE ${PROJECT_SOURCE_DIR}/tests)
cspace_set_warnings(bench_overlap)

add_executable(bench_visibility bench_visibility.cpp)
target_link_libraries(bench_visibility PRIVATE cspace::cspace benchmark::benchmark)
target_include_directories(bench_visibility PRIVATE ${PROJECT_SOURCE_DIR}/tests)
cspace_set_warnings(bench_visibility)

add_executable(bench_grid bench_grid.cpp)
target_link_libraries(bench_grid PRIVATE cspace::cspace benchmark::benchmark)
target_compile_definitions(bench_grid PRIVATE CSPACE_MOVINGAI_DIR="${PROJECT_SOURCE_DIR}/tests/data/movingai")
cspace_set_warnings(bench_grid)

add_executable(bench_anyangle bench_anyangle.cpp)
target_link_libraries(bench_anyangle PRIVATE cspace::cspace benchmark::benchmark)
target_compile_definitions(bench_anyangle PRIVATE CSPACE_MOVINGAI_DIR="${PROJECT_SOURCE_DIR}/tests/data/movingai")
cspace_set_warnings(bench_anyangle)

add_executable(bench_validate bench_validate.cpp)
target_link_libraries(bench_validate PRIVATE cspace::cspace benchmark::benchmark)
cspace_set_warnings(bench_validate)

# FCL's own box-box collide is the floor the collision figures are measured against.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl 0.7 REQUIRED)
add_executable(bench_collision bench_collision.cpp)
target_link_libraries(bench_collision PRIVATE cspace::cspace benchmark::benchmark fcl)
target_compile_definitions(bench_collision PRIVATE CSPACE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
cspace_set_warnings(bench_collision)
