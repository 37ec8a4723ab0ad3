#!/bin/sh
# SPDX-License-Identifier: MIT
# cspace-plan with the same --seed twice gives the same path; another seed another path.
# usage: check-plan-seed.sh CSPACE_PLAN SCENE [ARGS...]
set -eu
plan=$1
shift
path() {
  "$plan" "$@" --json | python3 -c 'import json, sys; print(json.load(sys.stdin)["path"])'
}
a=$(path "$@" --seed 42)
b=$(path "$@" --seed 42)
c=$(path "$@" --seed 43)
[ -n "$a" ] || { echo "no path printed"; exit 1; }
if [ "$a" != "$b" ]; then
  echo "seed 42 gave two different paths:"; echo "$a"; echo "$b"; exit 1
fi
if [ "$a" = "$c" ]; then
  echo "seeds 42 and 43 gave the same path (is the seed used?): $a"; exit 1
fi
echo "same seed, same path ($(printf '%s' "$a" | wc -c) characters); another seed, another path"
