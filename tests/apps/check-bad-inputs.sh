#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs every app on every file of tests/data/bad/ that it reads and checks the contract: exit
# status 1, the expected error (kept in NAME.expected) on stderr, nothing on stdout, and no
# output file created.
# check-bad-inputs.sh BAD_DIR APP_DIR ARENA_MAP WORK_DIR [K/M]
# With K/M, only the K-th of M shares of the files (so ctest can run the shares side by side).
set -u
bad=$1 bin=$2 arena=$3 work=$4 shard=${5:-1/1}
share=${shard%/*} shares=${shard#*/}
check=$(dirname "$0")/check-app.sh
mkdir -p "$work"
cases=0 failures=0
run() {
  local expected=$1
  shift
  cases=$((cases + 1))
  if ! "$check" --cd "$work" --exit 1 --empty-stdout --stderr "$expected" \
      --absent out.scene --absent out.svg --absent out.wkt -- "$@" >"$work/last.log" 2>&1; then
    failures=$((failures + 1))
    cat "$work/last.log"
  fi
}
index=0
for file in "$bad"/*; do
  case $file in *.expected) continue ;; esac
  index=$((index + 1))
  [ $(((index - 1) % shares + 1)) -eq "$share" ] || continue
  expected=$(head -n 1 "$file.expected")
  case $file in
    *.scene | *.wkt | *.poly)
      run "$expected" "$bin/cspace-convert" "$file" -o out.scene --svg out.svg
      run "$expected" "$bin/cspace-overlap" "$file" --svg out.svg --wkt out.wkt
      # A start or goal the file gives is used (and checked); --start/--goal only fill in
      # missing ones, since they would replace the file's.
      ends=()
      grep -Eq '^[[:space:]]*start[[:space:]]' "$file" || ends+=(--start 0 0)
      grep -Eq '^[[:space:]]*goal[[:space:]]' "$file" || ends+=(--goal 1 1)
      run "$expected" "$bin/visgraph" "$file" "${ends[@]}" --svg out.svg
      run "$expected" "$bin/cspace-bug" "$file" "${ends[@]}" --svg out.svg
      run "$expected" "$bin/cspace-grid" plan "$file" --cell 1 --start 0 0 --goal 1 1 --svg out.svg
      ;;
    *.map)
      run "$expected" "$bin/cspace-grid" plan "$file" --start 0 0 --goal 1 0 --svg out.svg
      run "$expected" "$bin/cspace-grid" audit "$file" --goal 0 0
      ;;
    *.scen)
      run "$expected" "$bin/cspace-grid" scen "$file" --map "$arena"
      ;;
  esac
done
# A file that does not exist, for every app (in the first share).
[ "$share" -eq 1 ] || { echo "$((cases - failures)) passed, $failures failed"; [ "$failures" -eq 0 ]; exit; }
missing="$work/no-such-file.scene"
for app in "cspace-convert" "cspace-overlap" "visgraph --start 0 0 --goal 1 1" "cspace-bug --start 0 0 --goal 1 1"; do
  # shellcheck disable=SC2086
  run "no-such-file.scene:1:1: error: cannot open file: No such file or directory" "$bin"/$app "$missing"
done
run "no-such-file.map:1:1: error: cannot open file" "$bin/cspace-grid" audit "$work/no-such-file.map" --goal 0 0
echo "$((cases - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
