# SPDX-License-Identifier: MIT
# A project outside cspace that finds the installed library, as a user's would.
cmake_minimum_required(VERSION 3.20)
project(cspace_consumer LANGUAGES CXX)

find_package(cspace 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE cspace::cspace)

# The OMPL layer: a second library of the same package.
add_executable(planning_consumer planning.cpp)
target_link_libraries(planning_consumer PRIVATE cspace::planning)
