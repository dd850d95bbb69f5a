# Checks on the committed sword, assets/sword.glb (docs/sword.md).
#
#   sword_glb_regenerates  make-sword, run into this build folder, writes the
#                          very bytes of assets/sword.glb: the committed file
#                          is the tool's output, not something edited by hand.
#   sword_glb_validates    the Khronos glTF Validator reports 0 errors and 0
#                          warnings. Skipped, not passed, when node is missing
#                          or the pinned package is not installed
#                          (scripts/install-validator).

add_test(NAME sword_glb_regenerates
  COMMAND ${CMAKE_COMMAND}
    -DMAKE_SWORD=$<TARGET_FILE:make-sword>
    -DGENERATED=${CMAKE_CURRENT_BINARY_DIR}/sword.glb
    -DCOMMITTED=${PROJECT_SOURCE_DIR}/assets/sword.glb
    -P ${CMAKE_CURRENT_SOURCE_DIR}/regenerate_and_compare.cmake)

find_program(GIMBAL_NODE_EXECUTABLE node)
if(GIMBAL_NODE_EXECUTABLE)
  # validate-gltf.mjs exits 77 when the package is not installed: checked at
  # test time, so installing it needs no new configure.
  add_test(NAME sword_glb_validates
    COMMAND ${GIMBAL_NODE_EXECUTABLE}
      ${PROJECT_SOURCE_DIR}/tools/validator/validate-gltf.mjs
      ${PROJECT_SOURCE_DIR}/assets/sword.glb)
  set_tests_properties(sword_glb_validates PROPERTIES SKIP_RETURN_CODE 77)
else()
  # Without node there is nothing to return 77; ctest skips on the message.
  add_test(NAME sword_glb_validates
    COMMAND ${CMAKE_COMMAND} -E echo
      "skipped: node was not found when configuring; install nodejs, run scripts/install-validator and configure again")
  set_tests_properties(sword_glb_validates PROPERTIES SKIP_REGULAR_EXPRESSION "^skipped:")
endif()
