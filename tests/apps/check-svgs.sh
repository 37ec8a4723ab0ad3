#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Every app's SVG explains itself and renders alike in a browser and in librsvg:
#   - a <title> and a visible title line naming the app, the scene and the settings;
#   - a legend entry for every layer drawn;
#   - cspace-overlap --thetas 4 draws four labelled panels, with the robot analysed;
#   - a Bug trace along an obstacle outline keeps its halo;
#   - headless Chromium and rsvg-convert draw nearly the same pixels (check-render.py).
# check-svgs.sh BIN_DIR DATA_DIR TESTS_DATA_DIR PYTHON WORK_DIR
set -u
bin=$1 data=$2 tdata=$3 python=$4 work=$5
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0
complain() { echo "FAIL: $*"; fail=1; }
run() { "$@" >/dev/null 2>err.txt || { complain "exit $?: $* ($(cat err.txt))"; }; }
has() {  # has FILE TEXT...
  local f=$1; shift
  for t in "$@"; do grep -qF -- "$t" "$f" || complain "$f lacks: $t"; done
}

run "$bin/cspace-convert" "$data/env1.scene" --svg convert.svg
has convert.svg "<title>cspace-convert: $data/env1.scene (2 obstacles)</title>" ">workspace bounds</text>" ">obstacle</text>" \
  ">start</text>" ">goal</text>" '<g id="legend">'

run "$bin/cspace-overlap" "$data/passages.scene" --thetas 4 --robot-rect 1 0.5 --svg overlap4.svg
has overlap4.svg "robot rect (--robot-rect), 4 headings</title>" ">heading 0 degrees</text>" ">heading 90 degrees</text>" \
  ">heading 180 degrees</text>" ">heading 270 degrees</text>" '<g id="panel-4"' '<g id="p4-cobstacles">' \
  ">C-obstacle Q = A + (-R)</text>" ">closed passage (obstacles apart, C-obstacles meet)</text>" \
  ">robot &apos;rect&apos; at start and goal</text>"
[ "$(grep -c '<g id="p[0-9]-legend">' overlap4.svg)" -eq 4 ] || complain "overlap4.svg: not one legend per panel"
# The robot drawn is the one analysed: --robot-rect wins over the scene's own robot.
run "$bin/cspace-overlap" "$data/narrow-gap.scene" --robot-rect 0.2 0.2 --svg overlap-rect.svg
has overlap-rect.svg "robot &apos;rect&apos; at start and goal" "C-obstacle Q = A + (-R)" "at 0 degrees</title>"
if grep -qF "robot &apos;box&apos;" overlap-rect.svg; then complain "overlap-rect.svg draws the scene's robot, not --robot-rect"; fi

run "$bin/visgraph" "$data/env1.scene" --robot "$data/robots/box.scene" --engine graph --show-graph --svg visgraph.svg
has visgraph.svg "<title>visgraph: $data/env1.scene, robot box (--robot $data/robots/box.scene) at 0 degrees, sweep graph, A*</title>" \
  ">free-space boundary (C-obstacles) of the reference point</text>" ">visibility graph edges (" \
  ">shortest path, length 12.436010149895708</text>" ">robot box along the path (at the goal: darker)</text>"
run "$bin/visgraph" "$data/pinch.scene" --pinches closed --show-graph --svg visgraph-mesh.svg
has visgraph-mesh.svg "<title>visgraph: $data/pinch.scene, point robot, navigation mesh (Polyanya), pinches closed</title>" \
  ">navigation mesh (" ">shortest path, length 3.414213562373095</text>"
run "$bin/visgraph" "$tdata/ring.scene" --svg visgraph-none.svg
has visgraph-none.svg ">no path: start and goal are in different components of the free region</text>" ">start</text>"

run "$bin/cspace-bug" "$data/bug-u.scene" --svg bug.svg
has bug.svg "<title>cspace-bug: $data/bug-u.scene, Bug 2, point robot, obstacle on the left</title>" \
  ">m-line (start to goal)</text>" ">Bug 2 trace, length 22</text>" ">hit points H1, H2, ...</text>" \
  ">leave points L1, L2, ...</text>" '<g id="halos">'
run "$bin/cspace-bug" compare "$data/bug-spiral.scene" --svg compare.svg
has compare.svg ">Bug 1 trace, length " ">Bug 2 trace, length " '<g id="halos">'
# Both halos are painted before (under) both traces, so neither trace hides the other.
awk '/<g id="halos">/{h=NR} /<g id="paths">/{p=NR} END{exit !(h && p && h < p)}' compare.svg ||
  complain "compare.svg: halos are not under the traces"

run "$bin/cspace-grid" plan "$tdata/movingai/arena.map" --start 1 11 --goal 20 24 --svg grid.svg
has grid.svg "<title>cspace-grid plan: $tdata/movingai/arena.map, 8-connected, octile costs, corner cutting off, astar with heuristic octile</title>" \
  ">blocked cell</text>" ">expanded cell (" ">path through cell centres, cost 24.384776310850235, 20 cells</text>"

run "$bin/cspace-bench" point env1 --planners RRTConnect,RTP,PRM --runs 3 --time 1 -q -o bench
has bench/time.svg "<title>env1-point (certified): time</title>" ">time per run (s) (log scale)</text>" ">n = 3 of 3</text>"
has bench/solved.svg ">exact solution (OMPL)</text>" ">exact and certified</text>"
cp bench/time.svg bench-time.svg && cp bench/states.svg bench-states.svg && cp bench/length.svg bench-length.svg &&
  cp bench/solved.svg bench-solved.svg

for f in *.svg; do xmllint --noout "$f" || complain "$f is not well-formed"; done
"$python" "$(dirname "$0")/check-render.py" render convert.svg overlap4.svg visgraph.svg visgraph-mesh.svg bug.svg compare.svg grid.svg \
  bench-time.svg bench-states.svg bench-length.svg bench-solved.svg ||
  complain "a browser draws an SVG differently from rsvg-convert"
[ "$fail" -eq 0 ] && echo "all SVG checks passed"
exit "$fail"
