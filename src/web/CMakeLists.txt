# The web page (docs/web.md): the lab core, the renderer and the panel of
# the window, built by em++ for WebGL2, in one folder that any static host
# serves: index.html, page.js (the page's own controls), gimbal-lab.js and
# gimbal-lab.wasm. scripts/web builds it into build/web/page.
set(GIMBAL_PAGE_DIR "${CMAKE_BINARY_DIR}/page")

add_executable(gimbal-lab-web main.cpp web_page.cpp)
target_link_libraries(gimbal-lab-web PRIVATE gimbal_lab_frame gimbal_app_lib gimbal_picture nlohmann_json::nlohmann_json)
gimbal_warnings(gimbal-lab-web)
set_target_properties(gimbal-lab-web PROPERTIES
  OUTPUT_NAME gimbal-lab
  SUFFIX .js
  RUNTIME_OUTPUT_DIRECTORY "${GIMBAL_PAGE_DIR}")

set(GIMBAL_PAGE_EXPORTS
  _main _gimbal_open_uploads _gimbal_restart _gimbal_tour_step _gimbal_dismiss_message _gimbal_scale_ui _gimbal_screenshot
  _gimbal_save _gimbal_open _gimbal_toggle_fullscreen _gimbal_state _gimbal_link_scene _gimbal_busy _gimbal_frames)
list(JOIN GIMBAL_PAGE_EXPORTS "," GIMBAL_PAGE_EXPORT_LIST)
target_link_options(gimbal-lab-web PRIVATE
  # emscripten's own GLFW 3 (JavaScript, no port) on a WebGL2 context.
  -sUSE_GLFW=3 -sUSE_WEBGL2=1 -sFULL_ES3=1 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sENVIRONMENT=web -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=64MB
  "-sEXPORTED_FUNCTIONS=[${GIMBAL_PAGE_EXPORT_LIST}]"
  "-sEXPORTED_RUNTIME_METHODS=[ccall,UTF8ToString,FS]")
foreach(file index.html page.js)
  configure_file(${file} "${GIMBAL_PAGE_DIR}/${file}" COPYONLY)
endforeach()
