#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs one app command and checks the contract: exit code, messages, files made or not made.
# check-app.sh [--exit N] [--stderr TEXT] [--stdout TEXT] [--stdout-lacks TEXT] [--empty-stdout] [--empty-stderr] [--absent FILE]
#              [--exists FILE] [--xml FILE] [--cd DIR] -- COMMAND ARGS...
set -u
expect_exit=0 stderr_has=() stdout_has=() stdout_lacks=() empty_stdout=0 empty_stderr=0 absent=() exists=() xml=() dir=.
while [ $# -gt 0 ]; do
  case $1 in
    --exit) expect_exit=$2; shift 2 ;;
    --stderr) stderr_has+=("$2"); shift 2 ;;
    --stdout) stdout_has+=("$2"); shift 2 ;;
    --stdout-lacks) stdout_lacks+=("$2"); shift 2 ;;
    --empty-stdout) empty_stdout=1; shift ;;
    --empty-stderr) empty_stderr=1; shift ;;
    --absent) absent+=("$2"); shift 2 ;;
    --exists) exists+=("$2"); shift 2 ;;
    --xml) xml+=("$2"); shift 2 ;;
    --cd) dir=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "check-app.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$dir" && cd "$dir" || exit 1
for f in "${absent[@]}" "${exists[@]}" "${xml[@]}"; do rm -f "$f"; done

# Few processes per check (bash builtins for the text checks): the suite runs hundreds.
out=.check-app.stdout err=.check-app.stderr
trap 'rm -f "$out" "$err"' EXIT
timeout 120 "$@" >"$out" 2>"$err"
status=$?
stdout_text=$(<"$out") stderr_text=$(<"$err")
fail=0
complain() { echo "FAIL: $*"; fail=1; }
[ "$status" -eq "$expect_exit" ] || complain "exit status $status, expected $expect_exit"
for t in "${stderr_has[@]}"; do [[ $stderr_text == *"$t"* ]] || complain "stderr lacks: $t"; done
for t in "${stdout_has[@]}"; do [[ $stdout_text == *"$t"* ]] || complain "stdout lacks: $t"; done
for t in "${stdout_lacks[@]}"; do [[ $stdout_text != *"$t"* ]] || complain "stdout has: $t"; done
[ "$empty_stdout" -eq 0 ] || [ ! -s "$out" ] || complain "stdout is not empty"
[ "$empty_stderr" -eq 0 ] || [ ! -s "$err" ] || complain "stderr is not empty"
for f in "${absent[@]}"; do [ ! -e "$f" ] || complain "$f was created"; done
for f in "${exists[@]}" "${xml[@]}"; do [ -s "$f" ] || complain "$f was not written"; done
for f in "${xml[@]}"; do xmllint --noout "$f" || complain "$f is not well-formed XML"; done
# Leftover temporary files from an interrupted atomic write.
shopt -s dotglob nullglob
for f in .cspace-*.tmp; do complain "temporary file left behind: $f"; done
if [ "$fail" -ne 0 ]; then
  echo "command: $*"
  echo "--- stdout"; head -c 4000 "$out"
  echo "--- stderr"; head -c 4000 "$err"
  exit 1
fi
echo "ok: $*"
