include(GimbalTests)
# Test files too are compiled a few to a unit (the top level's unity build):
# names local to a test file must differ from those of its neighbours.
# The tests' own code at -O1 in the optimised build: the code under test (the
# libraries) keeps -O2, and the files of many TEST bodies, whose compile time
# is mostly -O2's code generation, build in about half the time. The
# sanitized build keeps its -O0.
if(NOT GIMBAL_SANITIZE AND CMAKE_BUILD_TYPE MATCHES "Rel")
  add_compile_options(-O1)
endif()
add_subdirectory(io)
add_subdirectory(core)
add_subdirectory(cli)
add_subdirectory(scene)
add_subdirectory(assets)
add_subdirectory(render)
add_subdirectory(picture)
add_subdirectory(headless)
add_subdirectory(validator)
add_subdirectory(app)
add_subdirectory(bad)
add_subdirectory(files)
add_subdirectory(layering)
add_subdirectory(web)
# Every source as .clang-format lays it out (scripts/format fixes it).
add_test(NAME format.check COMMAND ${PROJECT_SOURCE_DIR}/scripts/format --check)
set_tests_properties(format.check PROPERTIES LABELS unit)
# The fuzz targets' seed corpora, replayed (a GIMBAL_FUZZ build adds the
# libFuzzer executables from the top level instead).
if(NOT GIMBAL_FUZZ)
  add_subdirectory(fuzz)
endif()
