# SPDX-License-Identifier: MIT
# cspace: 2-D collision geometry, configuration spaces and path planning.
cmake_minimum_required(VERSION 3.20)
project(cspace VERSION 0.1.0 DESCRIPTION "2-D collision geometry, C-spaces and path planning"
        LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(CSPACE_TOP_LEVEL ON)
else()
  set(CSPACE_TOP_LEVEL OFF)
endif()

# A plain `cmake -S . -B build` builds optimised code: Release unless a build type is given
# (single-configuration generators only, and only when cspace is the top-level project).
if(CSPACE_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (default Release)" FORCE)
  set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS Debug Release RelWithDebInfo MinSizeRel)
endif()

option(CSPACE_BUILD_TESTS "Build the cspace test suite" ${CSPACE_TOP_LEVEL})
option(CSPACE_BUILD_APPS "Build the cspace command-line apps" ${CSPACE_TOP_LEVEL})
option(CSPACE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${CSPACE_TOP_LEVEL})
option(CSPACE_BUILD_PYTHON "Build the Python bindings when Python 3 and pybind11 are found" ${CSPACE_TOP_LEVEL})

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(CspaceWarnings)
include(GNUInstallDirs)

add_subdirectory(lib)
if(CSPACE_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(CSPACE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(CSPACE_BUILD_TESTS)
  enable_testing()
endif()
# Before the tests: their package test installs and imports the module.
if(CSPACE_BUILD_PYTHON)
  find_package(Python3 COMPONENTS Interpreter Development)
  find_package(pybind11 2.10 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "cspace: Python bindings not built (needs Python 3 with its headers and pybind11)")
  endif()
endif()
if(CSPACE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
