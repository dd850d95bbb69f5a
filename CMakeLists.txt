cmake_minimum_required(VERSION 3.25)
project(GimbalLab VERSION 0.1.0 LANGUAGES C CXX)

# Gimbal Lab: a teaching tool for 3D rotations, Euler angles and gimbal lock.
# Layout and rules: see README.md and docs/.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GIMBAL_BUILD_TESTS "Build the tests" ON)
option(GIMBAL_BUILD_BENCH "Build the benchmarks in bench/" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GimbalWarnings)
include(EmbedFiles)

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_subdirectory(src/core)
add_subdirectory(src/scene)
add_subdirectory(src/assets)
add_subdirectory(src/ui)
add_subdirectory(src/render)
add_subdirectory(src/headless)
add_subdirectory(src/app)
add_subdirectory(src/cli)
add_subdirectory(tools)

if(GIMBAL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(GIMBAL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
