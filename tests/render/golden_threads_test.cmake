# Renders are the same whatever llvmpipe's thread count: SCENE rendered with
# LP_NUM_THREADS=1, 2 and 8 gives byte-identical PNGs, and that PNG passes
# the golden rule against GOLDEN (CHECK is golden_check). Run by ctest as
# `cmake -P golden_threads_test.cmake` with RENDER, CHECK, SCENE, SIZE,
# EXTRA_ARGS, GOLDEN and OUT (a folder).
separate_arguments(extra UNIX_COMMAND "${EXTRA_ARGS}")
file(MAKE_DIRECTORY "${OUT}")
set(first "")
foreach(threads IN ITEMS 1 2 8)
  set(png "${OUT}/threads_${threads}.png")
  file(REMOVE "${png}")
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env LP_NUM_THREADS=${threads} "${RENDER}" "${SCENE}" -o "${png}" --size ${SIZE} ${extra}
    RESULT_VARIABLE status ERROR_VARIABLE errors)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "gimbal-render failed with LP_NUM_THREADS=${threads}: ${errors}")
  endif()
  file(SHA256 "${png}" hash)
  if(first STREQUAL "")
    set(first "${hash}")
  elseif(NOT hash STREQUAL first)
    message(FATAL_ERROR "LP_NUM_THREADS=${threads} gives another image than 1 thread: ${png}")
  endif()
endforeach()
execute_process(COMMAND "${CHECK}" "${OUT}/threads_1.png" "${GOLDEN}" "${OUT}/threads.diff.png" RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the render does not pass the golden rule against ${GOLDEN}")
endif()
