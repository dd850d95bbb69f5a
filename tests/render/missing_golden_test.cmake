# A missing golden must fail on its own, with a message that says which file
# is missing and how to make it: runs golden_check (CHECK) on a real image
# (IMAGE) against a golden path that does not exist.
execute_process(
  COMMAND "${CHECK}" "${IMAGE}" "${MISSING}" "${MISSING}.diff.png"
  RESULT_VARIABLE status ERROR_VARIABLE errors)
if(status EQUAL 0)
  message(FATAL_ERROR "golden_check passed although the golden ${MISSING} does not exist")
endif()
if(NOT errors MATCHES "golden image missing" OR NOT errors MATCHES "update-goldens")
  message(FATAL_ERROR "golden_check's message does not say the golden is missing: ${errors}")
endif()
