# SPDX-License-Identifier: MIT
# Installs cspace into a temporary prefix, builds tests/package/consumer against it with
# find_package(cspace), and runs it on a shipped scene.
# Then runs every installed app from the prefix, with no library path set: they must find the
# installed library through their relative run path.
# Inputs: CSPACE_BINARY_DIR, CONSUMER_DIR, WORK_DIR, SCENE.
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install "${CSPACE_BINARY_DIR}" --prefix "${prefix}")
foreach(f include/cspace/cspace.hpp include/cspace/export.hpp lib/cmake/cspace/cspaceConfig.cmake
          lib/cmake/cspace/cspaceConfigVersion.cmake lib/libcspace.so.0.1.0)
  if(NOT EXISTS "${prefix}/${f}")
    # Debian's GNUInstallDirs may pick lib/<multiarch>; accept either.
    file(GLOB_RECURSE found "${prefix}/*/${f}")
    string(REPLACE "lib/" "" base "${f}")
    file(GLOB_RECURSE found_any "${prefix}/*${base}")
    if(NOT found AND NOT found_any)
      message(FATAL_ERROR "install is missing ${f}")
    endif()
  endif()
endforeach()
file(GLOB_RECURSE detail_headers "${prefix}/include/cspace/detail/*")
if(detail_headers)
  message(FATAL_ERROR "private headers were installed: ${detail_headers}")
endif()

run(${CMAKE_COMMAND} -S "${CONSUMER_DIR}" -B "${WORK_DIR}/build" "-DCMAKE_PREFIX_PATH=${prefix}")
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/consumer" "${SCENE}")
message(STATUS "${last_output}")
if(NOT last_output MATCHES "cspace 0.1.0\nobstacles: 2\n")
  message(FATAL_ERROR "unexpected consumer output:\n${last_output}")
endif()

run("${WORK_DIR}/build/planning_consumer" "${SCENE}")
message(STATUS "${last_output}")
if(NOT last_output MATCHES "status: exact\ncertified: yes\n")
  message(FATAL_ERROR "unexpected planning consumer output:\n${last_output}")
endif()

# The installed apps start (their run path finds the installed libcspace, not the build tree's).
set(ENV{LD_LIBRARY_PATH} "")
foreach(app cspace-convert cspace-overlap visgraph cspace-grid cspace-bug cspace-check cspace-plan)
  if(NOT EXISTS "${prefix}/bin/${app}")
    message(FATAL_ERROR "install is missing bin/${app}")
  endif()
  run("${prefix}/bin/${app}" --help)
endforeach()
run("${prefix}/bin/visgraph" "${SCENE}")
if(NOT last_output MATCHES "length: 11.68323850")
  message(FATAL_ERROR "unexpected output of the installed visgraph:\n${last_output}")
endif()
# The library it loaded is the installed one.
execute_process(COMMAND ldd "${prefix}/bin/visgraph" OUTPUT_VARIABLE linked)
string(REGEX MATCH "libcspace[^\n]*" cspace_line "${linked}")
string(FIND "${cspace_line}" "=> ${prefix}/" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the installed visgraph loads '${cspace_line}', not the library in ${prefix}")
endif()

# The installed Python package (when the bindings were built): Debian's python3 imports it from
# the prefix through PYTHONPATH alone, and its extension finds the installed libcspace.
if(PYTHON_EXECUTABLE AND PYTHON_INSTALL_DIR)
  if(NOT EXISTS "${prefix}/${PYTHON_INSTALL_DIR}/cspace/__init__.pyi")
    message(FATAL_ERROR "install is missing ${PYTHON_INSTALL_DIR}/cspace")
  endif()
  set(ENV{PYTHONPATH} "${prefix}/${PYTHON_INSTALL_DIR}")
  file(WRITE "${WORK_DIR}/use_module.py" "import sys\nimport cspace\n"
             "s = cspace.read_scene_file(sys.argv[1])\n"
             "print(cspace.__version__, cspace.__file__)\n"
             "print(round(cspace.VisibilityGraph(s).shortest_path(s.start, s.goal).length, 6))\n")
  run("${PYTHON_EXECUTABLE}" "${WORK_DIR}/use_module.py" "${SCENE}")
  message(STATUS "${last_output}")
  if(NOT last_output MATCHES "^0.1.0 ${prefix}/" OR NOT last_output MATCHES "\n11.683239")
    message(FATAL_ERROR "unexpected output of the installed Python module:\n${last_output}")
  endif()
endif()
