# gimbal_scene: the demo state (scene.h), its JSON form (scene_json) and the
# frame description built from it (frame). Depends on the core, GLM and
# nlohmann::json only. One source per line.
add_library(gimbal_scene STATIC
  frame.cpp
  lesson_composition.cpp
  lesson_drift.cpp
  lesson_frame.cpp
  lesson_hamilton.cpp
  lesson_lock_turn.cpp
  lesson_quat_lerp.cpp
  lesson_rotation2d.cpp
  lesson_sandwich.cpp
  lesson_sphere.cpp
  optimiser_frame.cpp
  palette.cpp
  path.cpp
  recording.cpp
  recording_bvh.cpp
  scene_edit.cpp
  scene_json.cpp)
target_include_directories(gimbal_scene PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gimbal_scene PUBLIC gimbal_core gimbal_io PRIVATE nlohmann_json::nlohmann_json)
gimbal_warnings(gimbal_scene)
