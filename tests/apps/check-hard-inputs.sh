#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs every app on every file of tests/data/hard/ that re-encodes a clean file (CRLF line
# ends, a byte-order mark, tabs and trailing spaces) and on the clean original, and checks that
# both give the same exit status and the same output, apart from the file name and timings.
# check-hard-inputs.sh HARD_DIR DATA_DIR MOVINGAI_DIR APP_DIR WORK_DIR
set -u
hard=$1 data=$2 movingai=$3 bin=$4 work=$5
mkdir -p "$work"
cases=0 failures=0

# The output of one run with the input's path replaced by FILE and timing lines dropped.
normalised() {
  local file=$1
  shift
  "$@" >"$work/out" 2>&1
  echo "exit $?"
  sed -e "s|$file|FILE|g" "$work/out" | grep -v -E '[0-9] ms|time:|per second|took'
}

# same VARIANT ORIGINAL APP [SUBCOMMAND] -- ARGS...: the app on VARIANT and on ORIGINAL.
same() {
  local variant=$1 original=$2
  shift 2
  local command=()
  while [ "$1" != "--" ]; do command+=("$1"); shift; done
  shift
  cases=$((cases + 1))
  local got want
  got=$(normalised "$variant" "$bin/${command[0]}" "${command[@]:1}" "$variant" "$@")
  want=$(normalised "$original" "$bin/${command[0]}" "${command[@]:1}" "$original" "$@")
  if [ "$got" != "$want" ]; then
    failures=$((failures + 1))
    echo "FAIL: ${command[*]} $(basename "$variant") $*"
    diff <(echo "$want") <(echo "$got") | head -20
  elif [ "${want%%$'\n'*}" != "exit 0" ]; then
    # The clean run must itself succeed for the comparison to mean something.
    failures=$((failures + 1))
    echo "FAIL: ${command[*]} $original $*: $want" | head -3
  fi
}

scene_apps() {
  local variant=$1 original=$2
  same "$variant" "$original" cspace-convert -- --to scene
  same "$variant" "$original" cspace-convert -- --to wkt
  same "$variant" "$original" cspace-overlap -- --robot-rect 1 1
  same "$variant" "$original" visgraph --
  same "$variant" "$original" visgraph -- --robot-rect 0.5 0.5 --engine graph --method reduced
  same "$variant" "$original" visgraph -- --robot-rect 0.5 0.5 --pinches closed
  same "$variant" "$original" cspace-bug --
  same "$variant" "$original" cspace-bug compare --
  same "$variant" "$original" cspace-grid plan -- --cell 0.5 --start 1 1 --goal 18 18
}

for variant in "$hard"/env1-*.scene; do scene_apps "$variant" "$data/env1.scene"; done

poly=$hard/l-room-bom-crlf.poly
same "$poly" "$data/l-room.poly" cspace-convert -- --to poly
same "$poly" "$data/l-room.poly" cspace-overlap -- --robot-rect 0.5 0.5
same "$poly" "$data/l-room.poly" visgraph -- --start 0.5 11 --goal 11 0.5
same "$poly" "$data/l-room.poly" cspace-bug -- --start 0.5 11 --goal 11 0.5

wkt=$hard/obstacles-bom-crlf-tabs.wkt
same "$wkt" "$data/obstacles.wkt" cspace-convert -- --to wkt
same "$wkt" "$data/obstacles.wkt" cspace-overlap -- --robot-rect 1 1
same "$wkt" "$data/obstacles.wkt" visgraph -- --start 1 1 --goal 9 9
same "$wkt" "$data/obstacles.wkt" cspace-bug -- --start 1 1 --goal 9 9

map=$hard/arena-bom-crlf.map
same "$map" "$movingai/arena.map" cspace-grid plan -- --start 1 11 --goal 46 35
same "$map" "$movingai/arena.map" cspace-grid audit -- --goal 1 11
cases=$((cases + 1))
got=$(normalised "$hard/arena-crlf.map.scen" "$bin/cspace-grid" scen "$hard/arena-crlf.map.scen" --map "$map" | sed "s|$map|MAP|")
want=$(normalised "$movingai/arena.map.scen" "$bin/cspace-grid" scen "$movingai/arena.map.scen" --map "$movingai/arena.map" |
  sed "s|$movingai/arena.map|MAP|")
if [ "$got" != "$want" ] || [ "${want%%$'\n'*}" != "exit 0" ]; then
  failures=$((failures + 1))
  echo "FAIL: cspace-grid scen on the CRLF scenario file"
  diff <(echo "$want") <(echo "$got") | head -20
fi

echo "$((cases - failures)) of $cases passed"
[ "$failures" -eq 0 ]
