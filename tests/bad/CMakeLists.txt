# The bad-input corpus, end to end through the binaries: make_bad.py writes
# the files (a test fixture, so nothing big is committed or built), and each
# case of expected.txt is one test, run by run_bad.py with a time and a
# memory limit.
# Debian's own python3 first (only its standard library is needed): a
# version manager's shim earlier in PATH costs about a second per start, once
# per case.
find_program(GIMBAL_BAD_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GIMBAL_BAD_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(GIMBAL_BAD_PYTHON ${Python3_EXECUTABLE})
endif()

set(GIMBAL_BAD_CORPUS "${CMAKE_CURRENT_BINARY_DIR}/corpus")
add_test(NAME bad.generate
  COMMAND ${GIMBAL_BAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/make_bad.py ${GIMBAL_BAD_CORPUS})
set_tests_properties(bad.generate PROPERTIES FIXTURES_SETUP gimbal_bad_corpus LABELS bad)

set(GIMBAL_BAD_RUN_OPTIONS)
if(GIMBAL_SANITIZE)
  # Slower, and its shadow memory needs another kind of memory limit.
  list(APPEND GIMBAL_BAD_RUN_OPTIONS --sanitized --seconds 20)
endif()

set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/expected.txt)
# Only KIND<TAB>FILE<TAB> of each case is taken, by a regular expression
# over the whole text: a message may hold ';' (CMake's list separator) or an
# unbalanced '[' (which joins list items), so the lines are never a list.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/expected.txt manifest)
string(REGEX MATCHALL "\n[a-z]+\t[^\t\n]+\t" cases "\n${manifest}")
foreach(case IN LISTS cases)
  if(NOT case MATCHES "^\n([a-z]+)\t([^\t]+)\t$")
    message(FATAL_ERROR "tests/bad/expected.txt: cannot read the case ${case}")
  endif()
  set(name "bad.${CMAKE_MATCH_1}.${CMAKE_MATCH_2}")
  add_test(NAME ${name}
    COMMAND ${GIMBAL_BAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_bad.py
      --manifest ${CMAKE_CURRENT_SOURCE_DIR}/expected.txt
      --corpus ${GIMBAL_BAD_CORPUS}
      --render $<TARGET_FILE:gimbal-render>
      --convert $<TARGET_FILE:gimbal-convert>
      --scene ${PROJECT_SOURCE_DIR}/assets/scenes/identity.json
      --name ${CMAKE_MATCH_2}
      ${GIMBAL_BAD_RUN_OPTIONS})
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED gimbal_bad_corpus LABELS bad TIMEOUT 60)
endforeach()
