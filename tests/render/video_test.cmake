# gimbal-render --video, run by ctest as `cmake -P video_test.cmake`.
# MODE:
#   no_ffmpeg  PATH holds no ffmpeg: exit 1, one line naming ffmpeg, no file.
#   piped      a stand-in ffmpeg that copies its input to the output: the
#              file holds exactly FRAMES raw RGBA frames of SIZE, and the
#              stand-in was asked for the container of OUT's extension.
#   failing    a stand-in ffmpeg that fails: exit 1, no file, no temporary.
#   real       the ffmpeg found at configure time makes an MP4 (an ftyp box).
# RENDER, SCENE and OUT (in an empty folder of its own) are given by ctest.
get_filename_component(folder "${OUT}" DIRECTORY)
file(REMOVE_RECURSE "${folder}")
file(MAKE_DIRECTORY "${folder}/bin")
set(size 64x36)
set(frames 5)

if(MODE STREQUAL "piped")
  file(WRITE "${folder}/bin/ffmpeg"
    "#!/bin/sh\nfor last in \"$@\"; do :; done\necho \"$@\" > \"${folder}/args.txt\"\nexec /bin/cat > \"$last\"\n")
elseif(MODE STREQUAL "failing")
  file(WRITE "${folder}/bin/ffmpeg" "#!/bin/sh\n/bin/cat > /dev/null\necho 'stand-in ffmpeg: failing' >&2\nexit 1\n")
endif()
if(EXISTS "${folder}/bin/ffmpeg")
  file(CHMOD "${folder}/bin/ffmpeg" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
endif()
set(path "${folder}/bin")
if(MODE STREQUAL "real" AND NOT EXISTS "${FFMPEG}")
  message(FATAL_ERROR "ffmpeg was not found when configuring (${FFMPEG}); scripts/test installs it")
endif()
if(MODE STREQUAL "real")
  get_filename_component(path "${FFMPEG}" DIRECTORY)
endif()

execute_process(
  COMMAND ${CMAKE_COMMAND} -E env "PATH=${path}"
          "${RENDER}" "${SCENE}" --video "${OUT}" --size ${size} --frames ${frames}
  RESULT_VARIABLE status ERROR_VARIABLE errors)
file(GLOB left "${folder}/.*")

if(MODE STREQUAL "no_ffmpeg" OR MODE STREQUAL "failing")
  if(NOT status EQUAL 1)
    message(FATAL_ERROR "expected exit 1, got ${status}: ${errors}")
  endif()
  # One line of our own (a failing ffmpeg prints its own lines before it).
  # (Counted by their prefix: a message may hold a semicolon, CMake's list separator.)
  string(REGEX MATCHALL "gimbal-render: " prefixes "${errors}")
  list(LENGTH prefixes count)
  string(REGEX MATCH "gimbal-render: [^\n]*\n" lines "${errors}")
  if(NOT count EQUAL 1 OR NOT lines MATCHES "ffmpeg")
    message(FATAL_ERROR "expected one line about ffmpeg on stderr (${count} found), got: ${errors}")
  endif()
  if(MODE STREQUAL "no_ffmpeg" AND NOT errors STREQUAL lines)
    message(FATAL_ERROR "expected nothing but that line, got: ${errors}")
  endif()
  if(EXISTS "${OUT}" OR left)
    message(FATAL_ERROR "a failed --video left a file behind: ${OUT} ${left}")
  endif()
  return()
endif()

if(NOT status EQUAL 0)
  message(FATAL_ERROR "gimbal-render --video failed (${status}): ${errors}")
endif()
if(left)
  message(FATAL_ERROR "a temporary file was left behind: ${left}")
endif()
file(SIZE "${OUT}" bytes)
if(MODE STREQUAL "piped")
  math(EXPR expected "64 * 36 * 4 * ${frames}")
  if(NOT bytes EQUAL expected)
    message(FATAL_ERROR "expected ${expected} bytes of raw frames, got ${bytes}")
  endif()
  file(READ "${folder}/args.txt" args)
  get_filename_component(ext "${OUT}" LAST_EXT)
  string(SUBSTRING "${ext}" 1 -1 container)
  if(NOT args MATCHES "-s 64x36 " OR NOT args MATCHES "-f ${container} ")
    message(FATAL_ERROR "ffmpeg was not asked for ${size} frames in ${container}: ${args}")
  endif()
else()
  file(READ "${OUT}" head LIMIT 8 OFFSET 4)
  if(NOT head STREQUAL "ftyp" AND NOT head MATCHES "^ftyp")
    message(FATAL_ERROR "${OUT} is not an MP4 (no ftyp box)")
  endif()
endif()
