# tools/: programs that make committed assets. They are built by the normal
# build and never run by it; tests/validator checks that their committed output
# is what they make today.
#
#   make-sword OUT.glb     the sword of assets/sword.glb (docs/sword.md)
#   make-aircraft OUT.glb  the aircraft of assets/aircraft.glb (docs/aircraft.md)
#   make-recordings OUT    the sample recordings of assets/recordings (docs/recordings.md)
#
# What they share: grid patches into meshes and the checks on them
# (mesh_builder.h), and the program that writes the parts as binary glTF
# (glb_writer.h).

# tinygltf's implementation is the one compiled into gimbal_assets (with its
# configuration, gimbal_tinygltf_config): no second copy of the heaviest file
# of the build, and Debian's libtinygltf.so is never linked.
add_library(gimbal_model_tool STATIC mesh_builder.cpp glb_writer.cpp)
target_link_libraries(gimbal_model_tool PUBLIC gimbal_assets gimbal_tinygltf_config gimbal_io glm::glm)
# Same bytes on every machine: no fused multiply-add where the target has one.
target_compile_options(gimbal_model_tool PUBLIC -ffp-contract=off)
gimbal_warnings(gimbal_model_tool)

add_executable(make-sword make_sword.cpp sword_geometry.cpp)
target_link_libraries(make-sword PRIVATE gimbal_model_tool)
gimbal_warnings(make-sword)

add_executable(make-aircraft make_aircraft.cpp aircraft_geometry.cpp)
target_link_libraries(make-aircraft PRIVATE gimbal_model_tool)
gimbal_warnings(make-aircraft)

# make-recordings OUT/NAME: the sample recordings of assets/recordings
# (docs/recordings.md), chosen by file name; the maths core and the atomic
# writer only.
add_executable(make-recordings make_recordings.cpp)
target_link_libraries(make-recordings PRIVATE gimbal_core gimbal_io)
target_compile_options(make-recordings PRIVATE -ffp-contract=off)
gimbal_warnings(make-recordings)
