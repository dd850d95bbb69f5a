# scripts/deps.sh — the one list of Debian 12 packages Gimbal Lab needs, and
# the function that installs whichever are missing. Sourced by scripts/run,
# scripts/test and the other scripts; not meant to be run on its own.

GIMBAL_PACKAGES=(
  # toolchain
  g++ cmake make ninja-build pkg-config lld   # lld: the linker (three times faster here)
  # libraries
  libglm-dev            # maths types
  libglfw3-dev          # the window (gimbal-lab)
  libimgui-dev          # the panel
  libtinygltf-dev       # glTF models
  nlohmann-json3-dev    # scenes, gimbal-convert
  libstb-dev            # images (tinygltf includes <stb_image.h>)
  libosmesa6-dev        # headless GL (gimbal-render)
  libegl-dev libegl-mesa0   # headless GL through EGL: GLVND's libEGL and Mesa's EGL driver (gimbal-render --backend egl)
  python3-glad          # the GL loader, generated at build time
  libpng-dev            # PNG output
  fonts-dejavu-core     # the UI font, embedded at build time
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev         # Eigen 3.4: the conventions test compares our Eigen form with eulerAngles (tests/core)
  xvfb xauth            # a display for the window tests
  xdotool               # the window tests that type and click (app.window)
  glslang-tools         # glslangValidator: every shader as GLSL 330 core and ES 300 (shaders.glslang)
  libgles-dev           # GLES3/gl3.h: src/render's GL calls checked against ES 3.0 (gl_calls.es3)
  clang-14 libclang-rt-14-dev   # fuzzers and sanitizers
  clang-format-14       # the layout of the sources (scripts/format, format.check)
)

# The web page (scripts/web) and its browser tests (tests/web): Debian's
# emscripten (em++ 3.1.6, emscripten's own GLFW, offline), Chromium
# (headless, WebGL2 through SwiftShader) and dpkg-dev, which unpacks
# ImGui's source package (scripts/fetch-imgui-sources). scripts/test
# installs them with the others, since every test runs.
GIMBAL_WEB_PACKAGES=(emscripten chromium dpkg-dev)

# Tools the tests need as commands, each with the Debian package that gives
# it: installed only when the command is missing (node and npm may come from
# a package of their own elsewhere). node and npm run the glTF validator
# (tests/validator); ffmpeg makes the real clip of video.real (tests/render).
GIMBAL_TEST_COMMANDS=(node:nodejs npm:npm ffmpeg:ffmpeg)

# The packages of GIMBAL_TEST_COMMANDS whose command is not on PATH.
gimbal_missing_command_packages() {
  local entry
  for entry in "${GIMBAL_TEST_COMMANDS[@]}"; do
    command -v "${entry%%:*}" >/dev/null 2>&1 || echo "${entry#*:}"
  done
}

# Only bench/ needs these (the gimbal-convert comparison with scipy), and the
# generators of the committed scipy reference cases (tests/data/operations,
# tests/data/conventions), which the tests read without scipy.
GIMBAL_BENCH_PACKAGES=(python3 python3-scipy)

gimbal_missing_packages() {
  local pkg
  for pkg in "$@"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || echo "$pkg"
  done
}

# gimbal_ensure_packages PKG... — installs the missing ones with apt-get.
gimbal_ensure_packages() {
  local missing
  mapfile -t missing < <(gimbal_missing_packages "$@")
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "Installing missing packages: ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then
      sudo=(sudo)
    else
      echo "error: missing packages (${missing[*]}) and not root; install them or run as root" >&2
      return 1
    fi
  fi
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq &&
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# The repository root, whatever folder a script is started from.
GIMBAL_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
GIMBAL_JOBS="$(nproc 2>/dev/null || echo 2)"
