# Tests of gimbal-convert: the library (conversions against DESIGN.md's
# reference table, every bad input and the field its message names, the fast
# batch scanner against the full parser), the operations compose, apply and
# interp (and against scipy's values, committed in tests/data/operations), the
# optimise subcommand, and the built binary end to end.
add_executable(gimbal_convert_tests
  test_batch.cpp
  test_batch_scan.cpp
  test_command_line.cpp
  test_convert.cpp
  test_from_tool.cpp
  test_gimbal_convert_binary.cpp
  test_operations.cpp
  test_operations_reference.cpp
  test_optimise.cpp
  test_trace_binary.cpp)
target_link_libraries(gimbal_convert_tests PRIVATE gimbal_convert_lib GTest::gtest_main)
# The end-to-end tests run the binary by its build path, and the reference
# tests read their data by its source path, never by the working directory.
target_compile_definitions(gimbal_convert_tests PRIVATE
  GIMBAL_CONVERT_PATH="$<TARGET_FILE:gimbal-convert>"
  GIMBAL_OPERATIONS_REFERENCE="${PROJECT_SOURCE_DIR}/tests/data/operations/reference.jsonl"
  GIMBAL_RECORDINGS_DIR="${PROJECT_SOURCE_DIR}/assets/recordings")
add_dependencies(gimbal_convert_tests gimbal-convert)
gimbal_warnings(gimbal_convert_tests)
gimbal_gtests(gimbal_convert_tests PREFIX "gimbal_convert.")
