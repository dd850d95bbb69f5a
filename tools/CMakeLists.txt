# tools/: programs that make committed assets. They are built by the normal
# build and never run by it; tests/validator checks that their committed output
# is what they make today.
#
#   make-sword OUT.glb     the sword of assets/sword.glb (docs/sword.md)

# tinygltf's implementation is the one compiled into gimbal_assets (with its
# configuration, gimbal_tinygltf_config): no second copy of the heaviest file
# of the build, and Debian's libtinygltf.so is never linked.
add_executable(make-sword make_sword.cpp sword_geometry.cpp)
target_link_libraries(make-sword PRIVATE gimbal_assets gimbal_tinygltf_config gimbal_io glm::glm)
# Same bytes on every machine: no fused multiply-add where the target has one.
target_compile_options(make-sword PRIVATE -ffp-contract=off)
gimbal_warnings(make-sword)
