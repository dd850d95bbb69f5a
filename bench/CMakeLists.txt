# Benchmarks (DESIGN.md: they print figures; no test asserts on time).
#
# gimbal_bench_core: the rotation core against GLM (docs/performance.md,
# "Rotation core against GLM"); run it through bench/run-core.sh.
# gimbal_lock_accuracy: recomposition error of ours and GLM's Euler extraction
# near gimbal lock, printed as a table.

add_executable(gimbal_bench_core
  core/bench_core.cpp
  core/equivalence.cpp
  core/inputs.cpp)
target_include_directories(gimbal_bench_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core)
target_link_libraries(gimbal_bench_core PRIVATE gimbal_core benchmark::benchmark)
# glm/gtx/euler_angles.hpp refuses to compile without it (DESIGN.md: defines
# on the target, never in sources).
target_compile_definitions(gimbal_bench_core PRIVATE GLM_ENABLE_EXPERIMENTAL)
gimbal_warnings(gimbal_bench_core)

add_executable(gimbal_lock_accuracy core/lock_accuracy.cpp)
target_include_directories(gimbal_lock_accuracy PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core)
target_link_libraries(gimbal_lock_accuracy PRIVATE gimbal_core)
target_compile_definitions(gimbal_lock_accuracy PRIVATE GLM_ENABLE_EXPERIMENTAL)
gimbal_warnings(gimbal_lock_accuracy)
