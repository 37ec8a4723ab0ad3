#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A scene file whose name is not UTF-8 (byte 0xFF): every app's --json still prints valid JSON,
# with U+FFFD for the bad byte, and exits 0.
# check-odd-name.sh BIN_DIR DATA_DIR WORK_DIR
set -u
bin=$1 data=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
f="bad-$(printf '\377').scene"
cp "$data/env1.scene" "$f"
fail=0
for cmd in "visgraph" "cspace-overlap" "cspace-bug" "cspace-bug compare"; do
  # shellcheck disable=SC2086
  out=$("$bin"/$cmd "$f" --json 2>err.txt)
  status=$?
  if [ "$status" -ne 0 ]; then echo "FAIL: $cmd exit $status: $(cat err.txt)"; fail=1; continue; fi
  printf '%s' "$out" | python3 -c 'import json,sys; json.load(sys.stdin)' || { echo "FAIL: $cmd: not JSON"; fail=1; }
  # Plain cspace-bug's JSON does not name the scene.
  [ "$cmd" = "cspace-bug" ] || [[ $out == *"bad-"$'\xef\xbf\xbd'".scene"* ]] || { echo "FAIL: $cmd: no U+FFFD in the name"; fail=1; }
done
[ "$fail" -eq 0 ] && echo "ok"
exit "$fail"
