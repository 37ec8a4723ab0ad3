# SPDX-License-Identifier: MIT
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx mpfr)
# FCL 0.7's exported target needs Eigen's config (found above with NO_MODULE) first.
find_package(fcl 0.7 REQUIRED)

# The sources compile once into an object library: the shared library is made of it, and the
# tests of private modules (tests/internal/) link the same objects directly.
add_library(cspace_objects OBJECT
  src/boundary/boundary.cpp
  src/boundary/node.cpp
  src/bug/bug.cpp
  src/bug/world.cpp
  src/collision/world.cpp
  src/core/error.cpp
  src/core/exact.cpp
  src/core/scene.cpp
  src/core/text.cpp
  src/cspace/minkowski.cpp
  src/cspace/overlap.cpp
  src/cspace/rectilinear.cpp
  src/cspace/region.cpp
  src/geometry/cgal_convert.cpp
  src/geometry/polygon.cpp
  src/geometry/validate.cpp
  src/grid/grid_map.cpp
  src/grid/heuristic.cpp
  src/grid/rasterize.cpp
  src/grid/scenario.cpp
  src/grid/search.cpp
  src/grid/polygon_map.cpp
  src/io/file.cpp
  src/io/lexer.cpp
  src/io/reader_common.cpp
  src/io/scene_reader.cpp
  src/io/scene_writer.cpp
  src/io/wkt.cpp
  src/io/poly.cpp
  src/io/formats.cpp
  src/io/queries.cpp
  src/visibility/geometry.cpp
  src/visibility/visibility_graph.cpp
  src/visibility/query_region.cpp
  src/mesh/navigation_mesh.cpp
  src/mesh/polyanya.cpp
  src/svg/svg.cpp
  src/svg/draw_scene.cpp
)
set_target_properties(cspace_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_compile_features(cspace_objects PUBLIC cxx_std_17)
target_include_directories(cspace_objects
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(cspace_objects
  PUBLIC Eigen3::Eigen CGAL::CGAL Boost::headers PkgConfig::GMPXX Threads::Threads fcl)
# The objects define the exported symbols (CSPACE_EXPORT means "export", not "import").
target_compile_definitions(cspace_objects PRIVATE cspace_EXPORTS
  CSPACE_VERSION_STRING="${PROJECT_VERSION}")
cspace_set_warnings(cspace_objects)

add_library(cspace SHARED $<TARGET_OBJECTS:cspace_objects>)
add_library(cspace::cspace ALIAS cspace)

include(GenerateExportHeader)
generate_export_header(cspace
  BASE_NAME CSPACE
  EXPORT_FILE_NAME "${PROJECT_BINARY_DIR}/include/cspace/export.hpp")

set_target_properties(cspace PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  EXPORT_NAME cspace)
target_compile_features(cspace PUBLIC cxx_std_17)
target_include_directories(cspace
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cspace
  PUBLIC Eigen3::Eigen
  PRIVATE CGAL::CGAL Boost::headers PkgConfig::GMPXX Threads::Threads fcl)

install(TARGETS cspace EXPORT cspaceTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/cspace DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES "${PROJECT_BINARY_DIR}/include/cspace/export.hpp"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cspace)

# --- cspace::planning: the OMPL layer (libcspace_planning.so) --------------------------------
# OMPL 1.5's config (Debian) defines variables, not a target; it links Boost's filesystem,
# serialization and system libraries, which scripts/install-deps installs.
find_package(ompl REQUIRED)
add_library(cspace_planning SHARED
  src/planning/ompl.cpp
  src/planning/plan.cpp
  src/planning/benchmark.cpp
)
add_library(cspace::planning ALIAS cspace_planning)
generate_export_header(cspace_planning
  BASE_NAME CSPACE_PLANNING
  EXPORT_FILE_NAME "${PROJECT_BINARY_DIR}/include/cspace/planning/export.hpp")
set_target_properties(cspace_planning PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  EXPORT_NAME planning)
target_compile_features(cspace_planning PUBLIC cxx_std_17)
# OMPL's own list also names /usr/include, which must not become a -isystem directory.
target_include_directories(cspace_planning SYSTEM PUBLIC ${OMPL_INCLUDE_DIR})
target_include_directories(cspace_planning PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(cspace_planning PUBLIC cspace ${OMPL_LIBRARIES})
cspace_set_warnings(cspace_planning)
install(TARGETS cspace_planning EXPORT cspaceTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES "${PROJECT_BINARY_DIR}/include/cspace/planning/export.hpp"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cspace/planning)

include(CMakePackageConfigHelpers)
set(CSPACE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/cspace)
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/cspaceConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/cspaceConfig.cmake"
  INSTALL_DESTINATION ${CSPACE_CMAKE_DIR})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/cspaceConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(EXPORT cspaceTargets NAMESPACE cspace:: DESTINATION ${CSPACE_CMAKE_DIR})
install(FILES "${PROJECT_BINARY_DIR}/cspaceConfig.cmake"
              "${PROJECT_BINARY_DIR}/cspaceConfigVersion.cmake"
        DESTINATION ${CSPACE_CMAKE_DIR})
export(EXPORT cspaceTargets NAMESPACE cspace:: FILE "${PROJECT_BINARY_DIR}/cspaceTargets.cmake")
