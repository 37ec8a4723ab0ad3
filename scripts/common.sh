# SPDX-License-Identifier: MIT
# Sourced by scripts/demo and scripts/test: where things are and how to build them.
CSPACE_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}

# cspace_build BUILD_DIR [CMAKE_ARGS...]: configure (once) and build with ccache and -j2;
# everything, or only the targets named in CSPACE_TARGETS (space-separated).
cspace_build() {
  local dir=$1
  shift
  # Debian's python3 (the one with numpy, pytest and matplotlib from apt), not another one that
  # comes first in PATH.
  local python=()
  if [ -x /usr/bin/python3 ]; then python=(-DPython3_EXECUTABLE=/usr/bin/python3); fi
  cmake -S "$CSPACE_ROOT" -B "$dir" -DCMAKE_BUILD_TYPE="${CSPACE_BUILD_TYPE:-RelWithDebInfo}" \
    -DCMAKE_CXX_COMPILER_LAUNCHER=ccache "${python[@]}" "$@" >"$dir.configure.log" 2>&1 ||
    { cat "$dir.configure.log" >&2; return 1; }
  # shellcheck disable=SC2086 # CSPACE_TARGETS is a list of target names
  cmake --build "$dir" -j2 ${CSPACE_TARGETS:+--target $CSPACE_TARGETS}
}

# cspace_build_sanitized: clang with AddressSanitizer and UndefinedBehaviorSanitizer (and the
# coverage hooks libFuzzer needs) into build-sanitize/. The vptr check is off: CGAL's
# In_place_list iterators downcast list nodes in a way it reports (inside CGAL, not cspace). No
# Python bindings there: an instrumented extension needs the sanitizer runtime preloaded into an
# uninstrumented python3.
cspace_build_sanitized() {
  mkdir -p "$CSPACE_ROOT/build-sanitize"
  local flags="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize=vptr -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  CSPACE_BUILD_TYPE=RelWithDebInfo cspace_build "$CSPACE_ROOT/build-sanitize" \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCSPACE_BUILD_BENCHMARKS=OFF -DCSPACE_BUILD_FUZZERS=ON -DCSPACE_PACKAGE_TEST=OFF \
    -DCSPACE_BUILD_PYTHON=OFF "$@"
}
