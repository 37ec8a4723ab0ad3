# SPDX-License-Identifier: MIT
find_package(CLI11 REQUIRED)

add_executable(cspace-convert cspace-convert/main.cpp)
target_link_libraries(cspace-convert PRIVATE cspace::cspace CLI11::CLI11)
cspace_set_warnings(cspace-convert)

find_package(nlohmann_json 3 REQUIRED)

add_executable(cspace-overlap cspace-overlap/main.cpp)
target_link_libraries(cspace-overlap PRIVATE cspace::cspace CLI11::CLI11 nlohmann_json::nlohmann_json)
cspace_set_warnings(cspace-overlap)

add_executable(visgraph visgraph/main.cpp)
target_link_libraries(visgraph PRIVATE cspace::cspace CLI11::CLI11 nlohmann_json::nlohmann_json)
cspace_set_warnings(visgraph)

add_executable(cspace-grid cspace-grid/main.cpp)
target_link_libraries(cspace-grid PRIVATE cspace::cspace CLI11::CLI11 nlohmann_json::nlohmann_json)
cspace_set_warnings(cspace-grid)

add_executable(cspace-bug cspace-bug/main.cpp)
target_link_libraries(cspace-bug PRIVATE cspace::cspace CLI11::CLI11 nlohmann_json::nlohmann_json)
cspace_set_warnings(cspace-bug)

add_executable(cspace-check cspace-check/main.cpp)
target_link_libraries(cspace-check PRIVATE cspace::cspace CLI11::CLI11 nlohmann_json::nlohmann_json)
cspace_set_warnings(cspace-check)

add_executable(cspace-plan cspace-plan/main.cpp)
target_link_libraries(cspace-plan PRIVATE cspace::planning CLI11::CLI11 nlohmann_json::nlohmann_json)
cspace_set_warnings(cspace-plan)

add_executable(cspace-bench cspace-bench/main.cpp cspace-bench/plots.cpp)
target_link_libraries(cspace-bench PRIVATE cspace::planning CLI11::CLI11 nlohmann_json::nlohmann_json)
cspace_set_warnings(cspace-bench)

# Installed apps find the installed library through a run path relative to themselves
# (bin/../lib), so they start from any prefix without LD_LIBRARY_PATH.
set(CSPACE_APPS cspace-convert cspace-overlap visgraph cspace-grid cspace-bug cspace-check cspace-plan cspace-bench)
file(RELATIVE_PATH cspace_bin_to_lib "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(${CSPACE_APPS} PROPERTIES INSTALL_RPATH "$ORIGIN/${cspace_bin_to_lib}")
# `cmake --build build --target cspace_apps`: the library and every app, built in parallel
# (what scripts/demo needs).
add_custom_target(cspace_apps DEPENDS ${CSPACE_APPS})
install(TARGETS ${CSPACE_APPS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
