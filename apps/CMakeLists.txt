# SPDX-License-Identifier: MIT
find_package(CLI11 REQUIRED)

add_executable(cspace-convert cspace-convert/main.cpp)
target_link_libraries(cspace-convert PRIVATE cspace::cspace CLI11::CLI11)
cspace_set_warnings(cspace-convert)

install(TARGETS cspace-convert RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
