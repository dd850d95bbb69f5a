# threejs_reference.cmake — ctest script for
# core.threejs_reference_regenerates: runs
# tools/threejs/make-reference.mjs (three.js itself, pinned in
# tools/threejs/package.json) into the build folder and fails unless its
# output is byte for byte the committed tests/data/conventions/threejs_reference.jsonl.
# Prints "skipped: ..." (ctest reports it as skipped) when three is not
# installed (scripts/install-threejs).
#
#   cmake -DNODE=node -DSCRIPT=make-reference.mjs -DGENERATED=OUT -DCOMMITTED=IN -P THIS
foreach(var NODE SCRIPT GENERATED COMMITTED)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "threejs_reference.cmake: -D${var}=... is required")
  endif()
endforeach()

execute_process(COMMAND "${NODE}" "${SCRIPT}" OUTPUT_FILE "${GENERATED}" RESULT_VARIABLE status)
if(status EQUAL 77)
  file(READ "${GENERATED}" why)
  message("${why}")
  return()
endif()
if(NOT status EQUAL 0)
  message(FATAL_ERROR "node ${SCRIPT} failed: ${status}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${GENERATED}" "${COMMITTED}" RESULT_VARIABLE differ)
if(NOT differ EQUAL 0)
  message(FATAL_ERROR "${COMMITTED} is not what three.js writes today (${GENERATED}); if the change is meant "
                      "(a new pinned version, a changed script), regenerate and commit: node ${SCRIPT} > ${COMMITTED}")
endif()
message(STATUS "${COMMITTED} is three.js's output, byte for byte")
