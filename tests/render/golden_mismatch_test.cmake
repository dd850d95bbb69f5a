# A picture that differs from its golden must fail, write a diff image and
# print the paths of the actual, the golden and the diff: runs golden_check
# (CHECK) on two different scenes' goldens (ACTUAL, GOLDEN).
file(REMOVE "${DIFF}")
execute_process(
  COMMAND "${CHECK}" "${ACTUAL}" "${GOLDEN}" "${DIFF}"
  RESULT_VARIABLE status ERROR_VARIABLE errors)
if(status EQUAL 0)
  message(FATAL_ERROR "golden_check passed for two different pictures")
endif()
if(NOT EXISTS "${DIFF}")
  message(FATAL_ERROR "no diff image was written to ${DIFF}")
endif()
foreach(path IN ITEMS "${ACTUAL}" "${GOLDEN}" "${DIFF}")
  string(FIND "${errors}" "${path}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the message does not name ${path}: ${errors}")
  endif()
endforeach()
