# gimbal-lab: the interactive lecture window. GLFW gives the window, the GL
# context (its loader goes to the renderer through glad) and input; ImGui's
# GLFW backend from Debian's libimgui turns that input into ImGui's; our own
# renderer draws everything (never imgui_impl_opengl3).
# The web page (src/web) links the same lab core against emscripten's GLFW.
if(NOT EMSCRIPTEN)
  pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
endif()

# What needs no window: the lab core (lab.h: the state and every command),
# the command line, scripted input, presets, the tour, the orientation dump
# and the key table; the tests link this.
add_library(gimbal_app_lib STATIC
  command_line.cpp
  input_queue.cpp
  keys.cpp
  lab.cpp
  orientation_dump.cpp
  presets.cpp
  script.cpp
  tour.cpp)
target_include_directories(gimbal_app_lib PUBLIC ${PROJECT_SOURCE_DIR}/src)
# keys.cpp needs only GLFW's key constants, not the library.
target_include_directories(gimbal_app_lib PRIVATE ${GLFW3_INCLUDE_DIRS})
target_link_libraries(gimbal_app_lib PUBLIC gimbal_lab gimbal_ui gimbal_assets gimbal_scene gimbal_io PRIVATE nlohmann_json::nlohmann_json)
gimbal_warnings(gimbal_app_lib)

# What both shells (this window and the web page, src/web) do around a
# frame: input to ImGui's GLFW backend, the picture's options, the panel.
add_library(gimbal_lab_frame STATIC lab_frame.cpp)
target_include_directories(gimbal_lab_frame PRIVATE ${GLFW3_INCLUDE_DIRS})
target_link_libraries(gimbal_lab_frame PUBLIC gimbal_app_lib gimbal_picture PkgConfig::IMGUI)
gimbal_warnings(gimbal_lab_frame)

# The presets, embedded so gimbal-lab runs from any folder. The order of the
# panel is kPresetFiles in presets.cpp.
set(GIMBAL_PRESET_SCENES
  identity lock_xyz sword_example lock_zxz xyz_extrinsic_lock yxz_near_lock
  lock_sides_differ general zyx_general zyz_general path_euler_vs_slerp path_matrix_lerp
  path_through_lock path_nlerp_speed path_matrix_lerp_shear optimiser_lock optimiser_harmless
  aerospace_pitch_lock)
list(TRANSFORM GIMBAL_PRESET_SCENES PREPEND ${PROJECT_SOURCE_DIR}/assets/scenes/)
list(TRANSFORM GIMBAL_PRESET_SCENES APPEND .json)
gimbal_embed_files(gimbal_app_lib FUNCTION presetScene FILES ${GIMBAL_PRESET_SCENES})

# The lecture tour: every assets/lecture/*.json, in the order of their names
# (tour.cpp sorts them again), so a step is added by adding a file.
file(GLOB GIMBAL_TOUR_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/lecture/*.json)
list(SORT GIMBAL_TOUR_SCENES)
set(GIMBAL_TOUR_NAMES "")
foreach(scene IN LISTS GIMBAL_TOUR_SCENES)
  get_filename_component(name ${scene} NAME)
  list(APPEND GIMBAL_TOUR_NAMES ${name})
endforeach()
list(JOIN GIMBAL_TOUR_NAMES "," GIMBAL_TOUR_FILES)
set_source_files_properties(tour.cpp PROPERTIES COMPILE_DEFINITIONS "GIMBAL_TOUR_FILES=\"${GIMBAL_TOUR_FILES}\"")
gimbal_embed_files(gimbal_app_lib FUNCTION tourScene FILES ${GIMBAL_TOUR_SCENES})

if(EMSCRIPTEN)
  return()
endif()
add_executable(gimbal-lab main.cpp app.cpp window_input.cpp window_bench.cpp glfw_window.cpp)
target_link_libraries(gimbal-lab PRIVATE gimbal_lab_frame gimbal_app_lib gimbal_picture gimbal_assets gimbal_scene PkgConfig::GLFW3
                                         PkgConfig::IMGUI)
gimbal_warnings(gimbal-lab)
install(TARGETS gimbal-lab)
