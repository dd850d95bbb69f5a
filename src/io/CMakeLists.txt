# gimbal_io: how every program meets the file system and the terminal:
# atomic writes, non-blocking regular-file reads, output checks, the signal
# cleanup table, standard output checks, strict number parsing, one-line
# messages, confined paths. No GL, no GLM, no JSON: every shell links it.
add_library(gimbal_io STATIC
  files.cpp
  messages.cpp
  numbers.cpp
  paths.cpp
  signals.cpp)
target_include_directories(gimbal_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
gimbal_warnings(gimbal_io)
