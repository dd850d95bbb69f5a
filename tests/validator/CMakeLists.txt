# Checks on the committed models, assets/sword.glb (docs/sword.md) and
# assets/aircraft.glb (docs/aircraft.md), for each <model>:
#
#   <model>_glb_regenerates  its tool (make-sword, make-aircraft), run into
#                            this build folder, writes the very bytes of
#                            assets/<model>.glb: the committed file is the
#                            tool's output, not something edited by hand.
#   <model>_glb_validates    the Khronos glTF Validator reports 0 errors and
#                            0 warnings. Skipped, not passed, when node is
#                            missing or the pinned package is not installed
#                            (scripts/install-validator).

find_program(GIMBAL_NODE_EXECUTABLE node)
foreach(model IN ITEMS sword aircraft)
  add_test(NAME ${model}_glb_regenerates
    COMMAND ${CMAKE_COMMAND}
      -DTOOL=$<TARGET_FILE:make-${model}>
      -DGENERATED=${CMAKE_CURRENT_BINARY_DIR}/${model}.glb
      -DCOMMITTED=${PROJECT_SOURCE_DIR}/assets/${model}.glb
      -P ${CMAKE_CURRENT_SOURCE_DIR}/regenerate_and_compare.cmake)

  if(GIMBAL_NODE_EXECUTABLE)
    # validate-gltf.mjs exits 77 when the package is not installed: checked at
    # test time, so installing it needs no new configure.
    add_test(NAME ${model}_glb_validates
      COMMAND ${GIMBAL_NODE_EXECUTABLE}
        ${PROJECT_SOURCE_DIR}/tools/validator/validate-gltf.mjs
        ${PROJECT_SOURCE_DIR}/assets/${model}.glb)
    set_tests_properties(${model}_glb_validates PROPERTIES SKIP_RETURN_CODE 77)
  else()
    # Without node there is nothing to return 77; ctest skips on the message.
    add_test(NAME ${model}_glb_validates
      COMMAND ${CMAKE_COMMAND} -E echo
        "skipped: node was not found when configuring; install nodejs, run scripts/install-validator and configure again")
    set_tests_properties(${model}_glb_validates PROPERTIES SKIP_REGULAR_EXPRESSION "^skipped:")
  endif()
endforeach()

# The sample recordings of assets/recordings (docs/recordings.md): each is
# make-recordings' output, byte for byte.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/recordings)
foreach(recording IN ITEMS aircraft_loop.csv spinning_top.csv arm.bvh)
  add_test(NAME recording_${recording}_regenerates
    COMMAND ${CMAKE_COMMAND}
      -DTOOL=$<TARGET_FILE:make-recordings>
      -DGENERATED=${CMAKE_CURRENT_BINARY_DIR}/recordings/${recording}
      -DCOMMITTED=${PROJECT_SOURCE_DIR}/assets/recordings/${recording}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/regenerate_and_compare.cmake)
endforeach()
