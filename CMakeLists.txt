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
# ASan + UBSan on everything built here (scripts/test --sanitize).
option(GIMBAL_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# libFuzzer targets in tests/fuzz (clang; scripts/fuzz), sanitizers included.
option(GIMBAL_FUZZ "Build the libFuzzer targets in tests/fuzz" OFF)

if(GIMBAL_SANITIZE OR GIMBAL_FUZZ)
  # Every error stops the program, so a test cannot pass over a report.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GIMBAL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GIMBAL_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# lld links a test executable in a third of the time of the default linker
# (0.8 s against 2.6 s for the sanitized gimbal-render, 50 MB with its line
# tables); about thirty executables are linked per build.
include(CheckLinkerFlag)
check_linker_flag(CXX "-fuse-ld=lld" GIMBAL_HAVE_LLD)
if(GIMBAL_HAVE_LLD)
  add_link_options(-fuse-ld=lld)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GimbalWarnings)
include(EmbedFiles)

if(EMSCRIPTEN)
  # The web page (scripts/web): the libraries it shares with the window,
  # and its shell, src/web. No tests, tools or benchmarks are built by em++:
  # the page's tests drive it in a browser (tests/web).
  include(WebDependencies)
else()
  find_package(glm REQUIRED)
  find_package(nlohmann_json 3.10 REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
endif()

# Sources are compiled a few to a unit (CMake's unity build): the headers
# they share (GLM, nlohmann, GoogleTest, ImGui) are parsed once per unit, not
# once per file, which halves the compile time of a clean build. Names local
# to a file (its anonymous namespace) must therefore differ from those of the
# other files of its library.
set(CMAKE_UNITY_BUILD ON)
add_subdirectory(src/io)
add_subdirectory(src/core)
add_subdirectory(src/scene)
add_subdirectory(src/assets)
add_subdirectory(src/lab)
add_subdirectory(src/ui)
add_subdirectory(src/render)
add_subdirectory(src/picture)
add_subdirectory(src/app)
if(EMSCRIPTEN)
  add_subdirectory(src/web)
  return()
endif()
add_subdirectory(src/headless)
add_subdirectory(src/cli)
add_subdirectory(tools)

if(GIMBAL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(GIMBAL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(GIMBAL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
