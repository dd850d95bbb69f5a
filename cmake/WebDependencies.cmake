# The libraries of the desktop build, for em++ (the web page: docs/web.md).
#
# Emscripten's CMake toolchain searches only its own sysroot, and em++ must
# never see /usr/include (glibc's headers and the host's GLFW header would
# shadow emscripten's), so the header-only libraries are reached through a
# folder of symbolic links to Debian's copies, and ImGui is compiled from
# Debian's source package (scripts/fetch-imgui-sources). The targets keep
# the names the desktop build's find_package and pkg_check_modules give,
# so the libraries' CMakeLists read the same for both builds.
set(GIMBAL_IMGUI_DIR "${PROJECT_SOURCE_DIR}/build/imgui-src" CACHE PATH
    "ImGui's sources (scripts/fetch-imgui-sources)")
if(NOT EXISTS "${GIMBAL_IMGUI_DIR}/imgui.cpp" OR NOT EXISTS "${GIMBAL_IMGUI_DIR}/backends/imgui_impl_glfw.cpp")
  message(FATAL_ERROR "${GIMBAL_IMGUI_DIR}: no ImGui sources; run scripts/fetch-imgui-sources first")
endif()

# The readers catch nlohmann's parse errors; em++ turns exceptions off by
# default, and a throw would then abort the page.
add_compile_options(-fexceptions)
add_link_options(-fexceptions)

set(GIMBAL_WEB_INCLUDE "${CMAKE_BINARY_DIR}/host-headers")
file(MAKE_DIRECTORY "${GIMBAL_WEB_INCLUDE}")
foreach(link IN ITEMS glm nlohmann tiny_gltf.h stb/stb_image.h stb/stb_image_write.h)
  get_filename_component(name "${link}" NAME)
  if(NOT EXISTS "/usr/include/${link}")
    message(FATAL_ERROR "/usr/include/${link} is missing (see scripts/deps.sh)")
  endif()
  file(CREATE_LINK "/usr/include/${link}" "${GIMBAL_WEB_INCLUDE}/${name}" SYMBOLIC)
endforeach()

add_library(glm::glm INTERFACE IMPORTED)
target_include_directories(glm::glm SYSTEM INTERFACE "${GIMBAL_WEB_INCLUDE}")
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
target_include_directories(nlohmann_json::nlohmann_json SYSTEM INTERFACE "${GIMBAL_WEB_INCLUDE}")
# src/assets reads GIMBAL_STB_INCLUDE_DIRS from pkg-config on the desktop.
set(GIMBAL_STB_INCLUDE_DIRS "${GIMBAL_WEB_INCLUDE}")

# ImGui as Debian builds libimgui, plus the GLFW backend (for input only:
# the page draws ImGui with our renderer, as the window does).
add_library(gimbal_imgui STATIC
  "${GIMBAL_IMGUI_DIR}/imgui.cpp"
  "${GIMBAL_IMGUI_DIR}/imgui_draw.cpp"
  "${GIMBAL_IMGUI_DIR}/imgui_tables.cpp"
  "${GIMBAL_IMGUI_DIR}/imgui_widgets.cpp"
  "${GIMBAL_IMGUI_DIR}/misc/cpp/imgui_stdlib.cpp"
  "${GIMBAL_IMGUI_DIR}/backends/imgui_impl_glfw.cpp")
target_include_directories(gimbal_imgui SYSTEM PUBLIC "${GIMBAL_IMGUI_DIR}" "${GIMBAL_IMGUI_DIR}/misc/cpp")
target_compile_options(gimbal_imgui PRIVATE -w)
add_library(PkgConfig::IMGUI ALIAS gimbal_imgui)
