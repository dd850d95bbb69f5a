# gimbal-convert: conversions between rotation forms and operations on them
# (compose, apply, interp), from flags or as JSON lines, and the trace of a
# recording (gimbal_scene's readers). The logic is a
# library so the tests and fuzzers call it directly; the executable only
# wires it to stdin, stdout and stderr.
add_library(gimbal_convert_lib STATIC
  batch.cpp
  batch_scan.cpp
  command_line.cpp
  convert.cpp
  operations.cpp
  optimise.cpp
  output.cpp
  trace.cpp)
target_include_directories(gimbal_convert_lib PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gimbal_convert_lib PUBLIC gimbal_core gimbal_io gimbal_scene nlohmann_json::nlohmann_json)
gimbal_warnings(gimbal_convert_lib)

add_executable(gimbal-convert main.cpp)
target_link_libraries(gimbal-convert PRIVATE gimbal_convert_lib gimbal_io)
gimbal_warnings(gimbal-convert)
