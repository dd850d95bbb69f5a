# gimbal_assets: everything that becomes a Model (model.h) for drawing.
#   glTF 2.0 loading with full validation (gltf_loader.h), in the files below;
#   procedural meshes (procedural.h/.cpp) join the library in their own issue:
#   add procedural.cpp to GIMBAL_ASSETS_SOURCES.

# stb only provides headers here; we compile stb_image ourselves. The web
# build's GIMBAL_STB_INCLUDE_DIRS come from cmake/WebDependencies.cmake.
if(NOT EMSCRIPTEN)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(GIMBAL_STB REQUIRED stb)
endif()

# How tinygltf 2.7.0 is configured: the same for every file that includes
# <tiny_gltf.h>, so that all of them see the same declarations. Why each one
# is set: see tinygltf_impl.cpp.
set(GIMBAL_TINYGLTF_DEFINITIONS
  TINYGLTF_NO_FS
  TINYGLTF_NO_EXTERNAL_IMAGE
  TINYGLTF_NO_STB_IMAGE
  TINYGLTF_NO_STB_IMAGE_WRITE)
# The same configuration for code elsewhere that includes <tiny_gltf.h> and
# links gimbal_assets, whose object files hold the one implementation
# (tools/glb_writer.cpp).
add_library(gimbal_tinygltf_config INTERFACE)
target_compile_definitions(gimbal_tinygltf_config INTERFACE ${GIMBAL_TINYGLTF_DEFINITIONS})
target_include_directories(gimbal_tinygltf_config SYSTEM INTERFACE ${GIMBAL_STB_INCLUDE_DIRS})
target_link_libraries(gimbal_tinygltf_config INTERFACE nlohmann_json::nlohmann_json)

# Third-party code (tinygltf, stb_image): built from source so that the
# sanitizer builds instrument it too, but without our -Werror warning set.
add_library(gimbal_assets_third_party OBJECT tinygltf_impl.cpp)
target_compile_definitions(gimbal_assets_third_party PRIVATE
  ${GIMBAL_TINYGLTF_DEFINITIONS}
  STB_IMAGE_STATIC STBI_ONLY_PNG STBI_ONLY_JPEG STBI_NO_STDIO
  # A backstop only: the loader checks LoadLimits::maxTextureSize first.
  STBI_MAX_DIMENSIONS=65536)
target_include_directories(gimbal_assets_third_party PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(gimbal_assets_third_party SYSTEM PRIVATE ${GIMBAL_STB_INCLUDE_DIRS})
target_link_libraries(gimbal_assets_third_party PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(gimbal_assets_third_party PRIVATE -w)

set(GIMBAL_ASSETS_SOURCES
  model.cpp
  glb_container.cpp
  json_guard.cpp
  model_files.cpp
  gltf_json_checks.cpp
  gltf_accessors.cpp
  gltf_convert.cpp
  image_checks.cpp
  gltf_loader.cpp
  builtin_models.cpp
  procedural.cpp)

add_library(gimbal_assets STATIC
  ${GIMBAL_ASSETS_SOURCES}
  $<TARGET_OBJECTS:gimbal_assets_third_party>)
target_include_directories(gimbal_assets PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(gimbal_assets PRIVATE ${GIMBAL_TINYGLTF_DEFINITIONS})
target_link_libraries(gimbal_assets
  PUBLIC glm::glm
  PRIVATE gimbal_io nlohmann_json::nlohmann_json)
gimbal_warnings(gimbal_assets)

# The built-in models (docs/sword.md, docs/aircraft.md): every program has a
# body to show, and a scene may name the aircraft.
gimbal_embed_files(gimbal_assets FUNCTION builtinAsset FILES ${PROJECT_SOURCE_DIR}/assets/sword.glb
                   ${PROJECT_SOURCE_DIR}/assets/aircraft.glb)
