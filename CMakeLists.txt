# legged-league: the UNSW United 2000 Sony legged robot software as a
# distributed system over Fast DDS. See shared DESIGN.md and README.md.
cmake_minimum_required(VERSION 3.20)
project(legged_league VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(LeggedWarnings)   # legged_project_target(): -Wall -Wextra -Werror
include(LeggedIdl)        # legged_add_idl_library(): fastddsgen at build time

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(box2d REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)

# The source tree root is compiled in so tools find configs/ when run from
# anywhere; every tool also accepts --config-dir.
set(LEGGED_SOURCE_DIR ${CMAKE_SOURCE_DIR})

enable_testing()

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(worldsim)
add_subdirectory(robot)
add_subdirectory(referee)
add_subdirectory(teamcomm)
add_subdirectory(engine)
add_subdirectory(launch)
add_subdirectory(tools)
add_subdirectory(tests)
add_subdirectory(bench)
