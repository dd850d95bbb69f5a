# gimbal_ui: ImGui panels and the overlay over the views. No GL calls.
add_library(gimbal_ui STATIC
  control_panel.cpp
  lesson_composition_view.cpp
  lesson_draw.cpp
  lesson_drift_view.cpp
  lesson_hamilton_view.cpp
  lesson_lock_turn_view.cpp
  lesson_quat_lerp_view.cpp
  lesson_rotation2d_view.cpp
  lesson_sandwich_view.cpp
  lesson_sphere_view.cpp
  lesson_view.cpp
  line_style.cpp
  optimiser_view.cpp
  overlay.cpp
  path_panel.cpp
  tools_panel.cpp
  ui_context.cpp)
target_include_directories(gimbal_ui PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gimbal_ui PUBLIC gimbal_lab gimbal_scene PkgConfig::IMGUI)
gimbal_warnings(gimbal_ui)

set(GIMBAL_FONT_DIR /usr/share/fonts/truetype/dejavu)
gimbal_embed_files(gimbal_ui FUNCTION fontFile FILES
  ${GIMBAL_FONT_DIR}/DejaVuSans.ttf
  ${GIMBAL_FONT_DIR}/DejaVuSans-Bold.ttf
  ${GIMBAL_FONT_DIR}/DejaVuSansMono.ttf)
