# tools/: programs that make committed assets. They are built by the normal
# build and never run by it; tests/validator checks that their committed output
# is what they make today.
#
#   make-sword OUT.glb     the sword of assets/sword.glb (docs/sword.md)

find_package(PkgConfig REQUIRED)
# tiny_gltf.h includes <stb_image.h>; Debian installs stb under /usr/include/stb.
pkg_check_modules(GIMBAL_TOOLS_STB REQUIRED stb)
find_path(GIMBAL_TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)

# tinygltf's implementation is third-party code: its own library, without our
# warning flags. Only the header is used from libtinygltf-dev; its shared
# library is not linked, so there is one definition of everything.
add_library(gimbal_tools_tinygltf STATIC tinygltf_impl.cpp)
target_include_directories(gimbal_tools_tinygltf SYSTEM
  PUBLIC ${GIMBAL_TINYGLTF_INCLUDE_DIR}
  PRIVATE ${GIMBAL_TOOLS_STB_INCLUDE_DIRS})
target_link_libraries(gimbal_tools_tinygltf PUBLIC nlohmann_json::nlohmann_json)

add_executable(make-sword make_sword.cpp sword_geometry.cpp)
target_link_libraries(make-sword PRIVATE gimbal_tools_tinygltf gimbal_io glm::glm)
# Same bytes on every machine: no fused multiply-add where the target has one.
target_compile_options(make-sword PRIVATE -ffp-contract=off)
gimbal_warnings(make-sword)
