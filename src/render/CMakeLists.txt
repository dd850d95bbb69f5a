# gimbal_render: the renderer for any current context, GL 3.3 core on the
# desktop and OpenGL ES 3.0 in the web build (docs/web.md), our ImGui
# renderer, and PNG images (the desktop only).
add_library(gimbal_render STATIC
  gl.cpp
  imgui_renderer.cpp
  renderer.cpp
  shader_source.cpp
  silhouette.cpp
  timing.cpp)
target_include_directories(gimbal_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gimbal_render PUBLIC gimbal_assets gimbal_scene nlohmann_json::nlohmann_json PkgConfig::IMGUI)
gimbal_warnings(gimbal_render)

if(EMSCRIPTEN)
  # WebGL2: OpenGL ES 3.0 and GLSL ES 3.00 (render/gl.h, shader_source.h).
  # Emscripten links the GL functions, so there is no loader; PNG files are
  # the browser's business (the page's screenshot is the canvas's own).
  target_compile_definitions(gimbal_render PUBLIC GIMBAL_GL_ES)
else()
  # glad2 generates the GL 3.3 core loader at build time.
  find_program(GLAD_EXECUTABLE glad REQUIRED)
  set(GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
  add_custom_command(
    OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
    # --reproducible: use the specification packaged with glad, never the network.
    COMMAND ${GLAD_EXECUTABLE} --quiet --api gl:core=3.3 --extensions= --reproducible
            --out-path ${GLAD_DIR} c
    COMMENT "Generating the GL 3.3 core loader with glad"
    VERBATIM)
  add_library(gimbal_glad STATIC ${GLAD_DIR}/src/gl.c)
  target_include_directories(gimbal_glad SYSTEM PUBLIC ${GLAD_DIR}/include)
  find_package(PNG REQUIRED)
  target_sources(gimbal_render PRIVATE image.cpp)
  target_link_libraries(gimbal_render PUBLIC gimbal_glad PNG::PNG)
endif()

file(GLOB GIMBAL_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag
  ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
gimbal_embed_files(gimbal_render FUNCTION shaderFile FILES ${GIMBAL_SHADERS})
