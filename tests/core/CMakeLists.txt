# Unit tests of the rotation core (gimbal_core): definitions against independent
# constructions, round trips in all 24 Euler conventions, the gimbal lock, the
# lecture's worked examples, and GLM's own extraction for comparison.
add_executable(gimbal_core_tests
  test_axis_angle.cpp
  test_basic_rotations.cpp
  test_composition.cpp
  test_conventions.cpp
  test_conventions_reference.cpp
  test_drift.cpp
  test_euler.cpp
  test_euler_lock.cpp
  test_euler_track.cpp
  test_hamilton.cpp
  test_interpolation.cpp
  test_lecture_examples.cpp
  test_lock.cpp
  test_long_runs.cpp
  test_optimiser.cpp
  test_quaternion.cpp
  test_sandwich.cpp
  test_stereographic.cpp)
target_link_libraries(gimbal_core_tests PRIVATE gimbal_core nlohmann_json::nlohmann_json GTest::gtest_main)
# The conventions' reference cases from three.js and scipy, by their source path.
target_compile_definitions(gimbal_core_tests PRIVATE
  GIMBAL_CONVENTIONS_DATA="${PROJECT_SOURCE_DIR}/tests/data/conventions")
# For glm/gtx/euler_angles.hpp, which the lock tests compare against.
target_compile_definitions(gimbal_core_tests PRIVATE GLM_ENABLE_EXPERIMENTAL)
gimbal_warnings(gimbal_core_tests)
# Prefixed and labelled so `ctest -L core` (or -R "^core\.") runs exactly these.
gimbal_gtests(gimbal_core_tests PREFIX "core." PROPERTIES LABELS core)

# The Eigen form of the conventions (core/conventions.h) against Eigen 3.4
# itself (libeigen3-dev, scripts/deps.sh), in a program of its own so that
# the core's tests need no Eigen; without Eigen it is reported as skipped.
find_package(Eigen3 3.3 NO_MODULE QUIET)
if(TARGET Eigen3::Eigen)
  add_executable(gimbal_core_eigen_tests test_conventions_eigen.cpp)
  target_link_libraries(gimbal_core_eigen_tests PRIVATE gimbal_core Eigen3::Eigen GTest::gtest_main)
  gimbal_warnings(gimbal_core_eigen_tests)
  gimbal_gtests(gimbal_core_eigen_tests PREFIX "core." PROPERTIES LABELS core)
else()
  add_test(NAME core.ConventionsEigen COMMAND ${CMAKE_COMMAND} -E echo
    "skipped: Eigen 3 was not found when configuring; install libeigen3-dev (scripts/deps.sh) and configure again")
  set_tests_properties(core.ConventionsEigen PROPERTIES SKIP_REGULAR_EXPRESSION "^skipped:" LABELS core)
endif()

# The committed three.js reference cases are what three.js writes
# (tools/threejs/make-reference.mjs); skipped without node or three.
find_program(GIMBAL_NODE_EXECUTABLE node)
if(GIMBAL_NODE_EXECUTABLE)
  add_test(NAME core.threejs_reference_regenerates
    COMMAND ${CMAKE_COMMAND}
      -DNODE=${GIMBAL_NODE_EXECUTABLE}
      -DSCRIPT=${PROJECT_SOURCE_DIR}/tools/threejs/make-reference.mjs
      -DGENERATED=${CMAKE_CURRENT_BINARY_DIR}/threejs_reference.jsonl
      -DCOMMITTED=${PROJECT_SOURCE_DIR}/tests/data/conventions/threejs_reference.jsonl
      -P ${CMAKE_CURRENT_SOURCE_DIR}/threejs_reference.cmake)
else()
  add_test(NAME core.threejs_reference_regenerates COMMAND ${CMAKE_COMMAND} -E echo
    "skipped: node was not found when configuring; install nodejs, run scripts/install-threejs and configure again")
endif()
set_tests_properties(core.threejs_reference_regenerates PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:"
  LABELS core)
