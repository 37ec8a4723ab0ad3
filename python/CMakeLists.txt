# SPDX-License-Identifier: MIT
# The Python bindings: package cspace/ with the extension cspace._cspace (pybind11). Added by
# the top-level CMakeLists.txt when Python 3 (interpreter and headers) and pybind11 are found
# (Debian: python3-dev pybind11-dev; the tests also need python3-numpy python3-pytest). When
# another python3 comes first in PATH (pyenv), configure with -DPython3_EXECUTABLE=/usr/bin/python3
# (scripts/common.sh does).

# Python3 first: pybind11's config then uses FindPython's Python3 (not its legacy finder).
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
find_package(pybind11 2.10 CONFIG REQUIRED)

pybind11_add_module(_cspace module.cpp engines.cpp planning.cpp)
target_link_libraries(_cspace PRIVATE cspace::cspace cspace::planning)
if(COMMAND cspace_set_warnings)
  cspace_set_warnings(_cspace)
endif()

# The package in the build tree: PYTHONPATH=${PROJECT_BINARY_DIR}/python imports it. The
# generator expression keeps multi-configuration generators from adding a Debug/ folder.
set(CSPACE_PYTHON_BUILD_DIR "${PROJECT_BINARY_DIR}/python/cspace")
set_target_properties(_cspace PROPERTIES LIBRARY_OUTPUT_DIRECTORY "$<1:${CSPACE_PYTHON_BUILD_DIR}>")
set(CSPACE_PYTHON_FILES __init__.py __init__.pyi py.typed)
foreach(file IN LISTS CSPACE_PYTHON_FILES)
  configure_file(cspace/${file} "${CSPACE_PYTHON_BUILD_DIR}/${file}" COPYONLY)
endforeach()

# Installed where the interpreter's own packages go, relative to its prefix: Python3_SITEARCH
# (on Debian /usr/lib/python3/dist-packages, on every Debian python3's sys.path) made relative to
# sys.prefix (/usr), so lib/python3/dist-packages under the install prefix. Relative, so that
# `cmake --install build --prefix DIR` (the package test) stays inside DIR; not
# ${CMAKE_INSTALL_LIBDIR}, which for the prefix /usr is lib/x86_64-linux-gnu, where Python does
# not look. Set the variable for another layout (e.g. lib/python3.11/site-packages).
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import sys; print(sys.prefix)"
                OUTPUT_VARIABLE cspace_python_prefix OUTPUT_STRIP_TRAILING_WHITESPACE)
file(RELATIVE_PATH cspace_python_site "${cspace_python_prefix}" "${Python3_SITEARCH}")
if(cspace_python_site STREQUAL "" OR cspace_python_site MATCHES "^\\.\\.")
  set(cspace_python_site "lib/python3/dist-packages")
endif()
set(CSPACE_PYTHON_INSTALL_DIR "${cspace_python_site}" CACHE STRING
    "Where the cspace Python package is installed, relative to the prefix")
# The installed module finds the installed libraries relative to itself, as the apps do.
file(RELATIVE_PATH cspace_python_to_lib "/prefix/${CSPACE_PYTHON_INSTALL_DIR}/cspace" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(_cspace PROPERTIES INSTALL_RPATH "$ORIGIN/${cspace_python_to_lib}")
install(TARGETS _cspace LIBRARY DESTINATION "${CSPACE_PYTHON_INSTALL_DIR}/cspace")
list(TRANSFORM CSPACE_PYTHON_FILES PREPEND "cspace/" OUTPUT_VARIABLE cspace_python_sources)
install(FILES ${cspace_python_sources} DESTINATION "${CSPACE_PYTHON_INSTALL_DIR}/cspace")

if(CSPACE_BUILD_TESTS)
  add_test(NAME python COMMAND "${Python3_EXECUTABLE}" -m pytest -q "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  set_tests_properties(python PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CSPACE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
