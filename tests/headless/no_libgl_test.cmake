# gimbal-render must not link libGL (DESIGN.md: OSMesa provides every GL
# function through OSMesaGetProcAddress; libGL in the same binary would
# shadow them). Reads the binary's NEEDED entries with readelf.
find_program(READELF readelf REQUIRED)
execute_process(COMMAND "${READELF}" -d "${BINARY}" OUTPUT_VARIABLE dynamic RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "readelf failed on ${BINARY}")
endif()
if(NOT dynamic MATCHES "libOSMesa")
  message(FATAL_ERROR "${BINARY} does not link libOSMesa:\n${dynamic}")
endif()
if(dynamic MATCHES "\\[lib(GL|GLX|OpenGL|EGL)\\.so")
  message(FATAL_ERROR "${BINARY} links a system GL library:\n${dynamic}")
endif()
