# regenerate_and_compare.cmake — ctest script for sword_glb_regenerates: runs
# make-sword into the build folder and fails unless its output is byte for
# byte the committed asset.
#
#   cmake -DMAKE_SWORD=EXE -DGENERATED=OUT.glb -DCOMMITTED=assets/sword.glb -P THIS
foreach(var MAKE_SWORD GENERATED COMMITTED)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "regenerate_and_compare.cmake: -D${var}=... is required")
  endif()
endforeach()

file(REMOVE "${GENERATED}")
execute_process(COMMAND "${MAKE_SWORD}" "${GENERATED}" RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "make-sword ${GENERATED} failed: ${status}")
endif()
if(NOT EXISTS "${COMMITTED}")
  message(FATAL_ERROR "${COMMITTED} is missing; make it with: make-sword ${COMMITTED}")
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
    "make-sword writes today: ${GENERATED} (${generated_size} bytes, sha256 "
    "${generated_hash}). If the change to tools/ is meant, regenerate and commit: "
    "make-sword ${COMMITTED}")
endif()
message(STATUS "${COMMITTED} is make-sword's output, byte for byte")
