# regenerate_and_compare.cmake — ctest script for <model>_glb_regenerates:
# runs a model tool (make-sword, make-aircraft) into the build folder and
# fails unless its output is byte for byte the committed asset.
#
#   cmake -DTOOL=EXE -DGENERATED=OUT.glb -DCOMMITTED=assets/sword.glb -P THIS
foreach(var TOOL GENERATED COMMITTED)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "regenerate_and_compare.cmake: -D${var}=... is required")
  endif()
endforeach()
get_filename_component(tool "${TOOL}" NAME)

file(REMOVE "${GENERATED}")
execute_process(COMMAND "${TOOL}" "${GENERATED}" RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${tool} ${GENERATED} failed: ${status}")
endif()
if(NOT EXISTS "${COMMITTED}")
  message(FATAL_ERROR "${COMMITTED} is missing; make it with: ${tool} ${COMMITTED}")
endif()

execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${GENERATED}" "${COMMITTED}"
                RESULT_VARIABLE differ)
if(NOT differ EQUAL 0)
  file(SIZE "${GENERATED}" generated_size)
  file(SIZE "${COMMITTED}" committed_size)
  file(SHA256 "${GENERATED}" generated_hash)
  file(SHA256 "${COMMITTED}" committed_hash)
  message(FATAL_ERROR
    "${COMMITTED} (${committed_size} bytes, sha256 ${committed_hash}) is not what "
    "${tool} writes today: ${GENERATED} (${generated_size} bytes, sha256 "
    "${generated_hash}). If the change to tools/ is meant, regenerate and commit: "
    "${tool} ${COMMITTED}")
endif()
message(STATUS "${COMMITTED} is ${tool}'s output, byte for byte")
