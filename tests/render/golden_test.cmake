# One golden-image test, run by ctest as `cmake -P golden_test.cmake`:
# renders SCENE with RENDER (gimbal-render) and EXTRA_ARGS into ACTUAL, then
# compares it with GOLDEN through CHECK (golden_check), writing DIFF on failure.
separate_arguments(extra UNIX_COMMAND "${EXTRA_ARGS}")
file(REMOVE "${ACTUAL}" "${DIFF}")
execute_process(
  COMMAND "${RENDER}" "${SCENE}" -o "${ACTUAL}" --size ${SIZE} ${extra}
  RESULT_VARIABLE status ERROR_VARIABLE errors)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "gimbal-render failed (${status}) for ${SCENE}: ${errors}")
endif()
if(DEFINED ENV{GIMBAL_UPDATE_GOLDENS})
  # scripts/update-goldens: the rendered image becomes the golden.
  file(COPY_FILE "${ACTUAL}" "${GOLDEN}")
  message(STATUS "updated ${GOLDEN}")
  return()
endif()
execute_process(
  COMMAND "${CHECK}" "${ACTUAL}" "${GOLDEN}" "${DIFF}" ${CHANNEL_TOLERANCE} ${MAX_FRACTION}
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "golden comparison failed for ${SCENE}")
endif()
