# gimbal_core: the rotation mathematics of the lecture. GLM and nothing else.
add_library(gimbal_core STATIC
  axis_angle.cpp
  composition.cpp
  conventions.cpp
  basic_rotations.cpp
  drift.cpp
  euler.cpp
  euler_track.cpp
  hamilton.cpp
  interpolation.cpp
  lock.cpp
  matrix.cpp
  optimiser.cpp
  quaternion.cpp
  sandwich.cpp
  stereographic.cpp)
target_include_directories(gimbal_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gimbal_core PUBLIC glm::glm)
gimbal_warnings(gimbal_core)
