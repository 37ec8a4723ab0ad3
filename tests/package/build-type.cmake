# SPDX-License-Identifier: MIT
# A plain configure (no CMAKE_BUILD_TYPE) of cspace as the top-level project builds Release, and
# CGAL has nothing to warn about. Inputs: SOURCE_DIR, WORK_DIR.
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}" -DCSPACE_BUILD_TESTS=OFF
                        -DCSPACE_BUILD_APPS=OFF -DCSPACE_BUILD_BENCHMARKS=OFF
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "configure failed:\n${out}\n${err}")
endif()
file(STRINGS "${WORK_DIR}/CMakeCache.txt" type REGEX "^CMAKE_BUILD_TYPE:")
if(NOT type MATCHES "=Release$")
  message(FATAL_ERROR "a plain configure has build type '${type}', not Release")
endif()
if("${out}${err}" MATCHES "CMAKE_BUILD_TYPE")
  message(FATAL_ERROR "the configure still warns about the build type:\n${out}\n${err}")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
