# The fuzz targets of the glTF loader, the scene JSON reader,
# gimbal-convert's --batch line reader and the CSV and BVH recording readers,
# built two ways:
# - GIMBAL_FUZZ=ON (clang only; scripts/fuzz): libFuzzer executables. The
#   whole build is compiled with -fsanitize=fuzzer-no-link,address,undefined
#   (top-level CMakeLists.txt); only these link libFuzzer's main.
# - otherwise, with the tests: replay_<target>, the same entry point with a
#   main of our own (replay_main.cpp) that runs every file of the seed corpus
#   corpus/<target>/ once; ctest runs it as fuzz.replay.<target>, in the
#   normal and the sanitized builds.
set(GIMBAL_FUZZ_TARGETS fuzz_gltf fuzz_scene fuzz_batch fuzz_csv_recording fuzz_bvh_recording)
set(fuzz_gltf_library gimbal_assets)
set(fuzz_scene_library gimbal_scene)
set(fuzz_batch_library gimbal_convert_lib)
set(fuzz_csv_recording_library gimbal_scene)
set(fuzz_bvh_recording_library gimbal_scene)
foreach(target IN LISTS GIMBAL_FUZZ_TARGETS)
  if(GIMBAL_FUZZ)
    add_executable(${target} ${target}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target_name replay_${target})
    add_executable(${target_name} ${target}.cpp replay_main.cpp)
    add_test(NAME fuzz.replay.${target}
      COMMAND ${target_name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz.replay.${target} PROPERTIES LABELS fuzz)
    set(target ${target_name})
  endif()
  string(REPLACE "replay_" "" base ${target})
  target_link_libraries(${target} PRIVATE ${${base}_library})
  gimbal_warnings(${target})
endforeach()
