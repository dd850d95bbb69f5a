# Unit tests of gimbal_scene's JSON form: exact round trips, every error
# message, warnings, hostile input (duplicates, deep nesting, size), atomic
# saving, the field table, and every scene shipped in assets/scenes; of the
# enums' name tables; and of the frame description (layout of views and
# panel, lock marks).
add_executable(gimbal_scene_tests
  test_frame.cpp
  test_lesson_composition.cpp
  test_lesson_hamilton.cpp
  test_lesson_lock_turn.cpp
  test_lesson_sandwich.cpp
  test_lesson_quat_lerp.cpp
  test_lesson_sphere.cpp
  test_lessons.cpp
  test_name_tables.cpp
  test_optimiser_frame.cpp
  test_path.cpp
  test_recording.cpp
  test_scene_assets.cpp
  test_scene_errors.cpp
  test_scene_field_table.cpp
  test_scene_files.cpp
  test_scene_round_trip.cpp)
target_link_libraries(gimbal_scene_tests PRIVATE gimbal_scene nlohmann_json::nlohmann_json GTest::gtest_main)
# Test data by absolute path, never through the working directory.
target_compile_definitions(gimbal_scene_tests PRIVATE GIMBAL_SCENES_DIR="${PROJECT_SOURCE_DIR}/assets/scenes"
  GIMBAL_RECORDINGS_DIR="${PROJECT_SOURCE_DIR}/assets/recordings")
gimbal_warnings(gimbal_scene_tests)
# The prefix lets `ctest -R scene` select exactly these tests.
gimbal_gtests(gimbal_scene_tests PREFIX "scene.")
