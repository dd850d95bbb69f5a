# libFuzzer targets (GIMBAL_FUZZ=ON, clang only): the glTF loader, the scene
# JSON reader and gimbal-convert's --batch line reader. The whole build is
# compiled with -fsanitize=fuzzer-no-link,address,undefined (top-level
# CMakeLists.txt); only these executables link libFuzzer's main.
# Run them with scripts/fuzz; seeds are in corpus/<target>/.
foreach(target fuzz_gltf fuzz_scene fuzz_batch)
  add_executable(${target} ${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  gimbal_warnings(${target})
endforeach()
target_link_libraries(fuzz_gltf PRIVATE gimbal_assets)
target_link_libraries(fuzz_scene PRIVATE gimbal_scene)
target_link_libraries(fuzz_batch PRIVATE gimbal_convert_lib)
