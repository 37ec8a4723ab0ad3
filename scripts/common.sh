# SPDX-License-Identifier: MIT
# Sourced by scripts/demo and scripts/test: where things are and how to build them.
CSPACE_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}

# cspace_build BUILD_DIR [CMAKE_ARGS...]: configure (once) and build with ccache and -j2.
cspace_build() {
  local dir=$1
  shift
  cmake -S "$CSPACE_ROOT" -B "$dir" -DCMAKE_BUILD_TYPE="${CSPACE_BUILD_TYPE:-RelWithDebInfo}" \
    -DCMAKE_CXX_COMPILER_LAUNCHER=ccache "$@" >"$dir.configure.log" 2>&1 ||
    { cat "$dir.configure.log"; return 1; }
  cmake --build "$dir" -j2
}
