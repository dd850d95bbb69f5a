# A one-character change in a real render fails the golden rule: SCENE with
# its first "45°" turned into "46°" (a caption's digit) is rendered and must
# not pass against GOLDEN, while the scene as it is passes. Run by ctest as
# `cmake -P golden_caption_test.cmake` with RENDER, CHECK, SCENE, SIZE,
# EXTRA_ARGS, GOLDEN and OUT (a folder).
separate_arguments(extra UNIX_COMMAND "${EXTRA_ARGS}")
file(MAKE_DIRECTORY "${OUT}")
file(READ "${SCENE}" text)
string(FIND "${text}" "45°" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${SCENE} has no \"45°\" to change")
endif()
string(SUBSTRING "${text}" 0 ${at} before)
math(EXPR rest "${at} + 2")
string(SUBSTRING "${text}" ${rest} -1 after)
file(WRITE "${OUT}/changed.json" "${before}46${after}")
foreach(case IN ITEMS same changed)
  set(scene "${SCENE}")
  if(case STREQUAL "changed")
    set(scene "${OUT}/changed.json")
  endif()
  execute_process(COMMAND "${RENDER}" "${scene}" -o "${OUT}/${case}.png" --size ${SIZE} ${extra}
                  RESULT_VARIABLE status ERROR_VARIABLE errors)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "gimbal-render failed for ${scene}: ${errors}")
  endif()
  execute_process(COMMAND "${CHECK}" "${OUT}/${case}.png" "${GOLDEN}" "${OUT}/${case}.diff.png"
                  RESULT_VARIABLE status OUTPUT_VARIABLE figures ERROR_VARIABLE figures)
  if(case STREQUAL "same" AND NOT status EQUAL 0)
    message(FATAL_ERROR "the unchanged scene fails against its golden: ${figures}")
  endif()
  if(case STREQUAL "changed" AND status EQUAL 0)
    message(FATAL_ERROR "45° changed to 46° in the caption passes the golden rule: ${figures}")
  endif()
endforeach()
