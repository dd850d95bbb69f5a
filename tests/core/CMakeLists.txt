# Unit tests of the rotation core (gimbal_core): definitions against independent
# constructions, round trips in all 24 Euler conventions, the gimbal lock, the
# lecture's worked examples, and GLM's own extraction for comparison.
add_executable(gimbal_core_tests
  test_axis_angle.cpp
  test_basic_rotations.cpp
  test_composition.cpp
  test_conventions.cpp
  test_drift.cpp
  test_euler.cpp
  test_euler_lock.cpp
  test_hamilton.cpp
  test_interpolation.cpp
  test_lecture_examples.cpp
  test_lock.cpp
  test_long_runs.cpp
  test_optimiser.cpp
  test_quaternion.cpp
  test_sandwich.cpp
  test_stereographic.cpp)
target_link_libraries(gimbal_core_tests PRIVATE gimbal_core GTest::gtest_main)
# For glm/gtx/euler_angles.hpp, which the lock tests compare against.
target_compile_definitions(gimbal_core_tests PRIVATE GLM_ENABLE_EXPERIMENTAL)
gimbal_warnings(gimbal_core_tests)
# Prefixed and labelled so `ctest -L core` (or -R "^core\.") runs exactly these.
gimbal_gtests(gimbal_core_tests PREFIX "core." PROPERTIES LABELS core)
