#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The apps on a star-shaped polygon of N vertices (default 1,000,000) made by
# tests/data/hard/star.awk, each answer checked against an independent computation in awk:
#   cspace-convert  reads and writes it; writing the written file again gives the same file,
#                   with the same N coordinates pairs of the same values
#   cspace-overlap  star and a rectangle over its tips: overlapping, with the area that clipping
#                   the star to the rectangle gives; a rectangle just outside: disjoint
#   cspace-bug      Bug 2 across it: one hit, one leave, and the length of the two straight
#                   pieces plus the boundary between them (either way round)
#   cspace-grid     the rasterised star (10-unit cells) plans exactly like the map of the cells
#                   that meet the open disk of radius 1000 (the star's spikes are far denser
#                   than the cells)
#   visgraph        on a 10,000-vertex star (the graph is quadratic in the vertices): the
#                   shortest path around it is the one around its circumscribed circle, to 1e-6
# check-star.sh APP_DIR STAR_AWK WORK_DIR [N]
set -u
bin=$1 star_awk=$2 work=$3 n=${4:-1000000}
mkdir -p "$work"
cd "$work" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

awk -v n="$n" -f "$star_awk" >star.scene
{ cat star.scene; echo "rect B 995 -1 10 2"; echo "rect C 1001 10 5 5"; } >star-rects.scene

# cspace-convert: a round trip keeps every value; a second one changes nothing.
rm -f round.scene round2.scene
"$bin/cspace-convert" star.scene -o round.scene || fail "cspace-convert star.scene"
"$bin/cspace-convert" round.scene -o round2.scene || fail "cspace-convert round.scene"
cmp -s round.scene round2.scene || fail "a second round trip changed the file"
awk -v n="$n" '$1 == "obstacle" && FILENAME == ARGV[1] { a = $0 }
     $1 == "obstacle" && FILENAME == ARGV[2] { b = $0 }
     END {
       na = split(a, x, " "); nb = split(b, y, " ")
       if (na != nb || na != 2 * n + 2) { print "token counts " na " and " nb; exit 1 }
       for (i = 3; i <= na; i++) if (x[i] + 0 != y[i] + 0) { print "token " i ": " x[i] " vs " y[i]; exit 1 }
     }' star.scene round.scene || fail "the written star differs from the read one"

# cspace-overlap: the area of star ∩ [995, 1005] x [-1, 1] by Sutherland-Hodgman in awk.
area=$(awk '
  function clip(a, c, inside_is_ge,   m, i, j, px, py, qx, qy, pv, qv, pin, qin, t, k) {
    # Keeps the part with coordinate a (1: x, 2: y) >= c (inside_is_ge) or <= c.
    m = 0
    for (i = 1; i <= cn; i++) {
      j = i % cn + 1
      px = cx[i]; py = cy[i]; qx = cx[j]; qy = cy[j]
      pv = (a == 1) ? px : py; qv = (a == 1) ? qx : qy
      pin = inside_is_ge ? pv >= c : pv <= c
      qin = inside_is_ge ? qv >= c : qv <= c
      if (pin) { m++; ox[m] = px; oy[m] = py }
      if (pin != qin && pv != c && qv != c) {
        t = (c - pv) / (qv - pv); m++; ox[m] = px + t * (qx - px); oy[m] = py + t * (qy - py)
      }
    }
    cn = m
    for (k = 1; k <= m; k++) { cx[k] = ox[k]; cy[k] = oy[k] }
  }
  $1 == "obstacle" {
    cn = 0
    for (i = 3; i < NF; i += 2) { cn++; cx[cn] = $i; cy[cn] = $(i + 1) }
    clip(2, -1, 1); clip(1, 1005, 0); clip(2, 1, 0); clip(1, 995, 1)
    s = 0
    for (i = 1; i <= cn; i++) { j = i % cn + 1; s += (cx[i] - 1000) * cy[j] - (cx[j] - 1000) * cy[i] }
    printf "%.12g\n", (s < 0 ? -s : s) / 2
  }' star.scene)
overlap=$("$bin/cspace-overlap" star-rects.scene) || fail "cspace-overlap star-rects.scene"
# The app prints the exact area's nearest double; awk's clipping in doubles agrees to 1e-9.
row=$(echo "$overlap" | grep -E '^star +B ')
echo "$row" | awk -v want="$area" '{
    n = 0
    for (i = 1; i <= NF; i++) if ($i == "(area") { v = $(i + 1); sub(/\)$/, "", v); got[++n] = v }
    if (n != 2 || $3 != "overlapping") exit 1
    for (k = 1; k <= 2; k++) if ((got[k] - want) ^ 2 > (1e-9 * want) ^ 2) exit 1
  }' || fail "cspace-overlap: expected star-B overlapping twice with area $area; got: $row"
echo "$overlap" | grep -Eq "^star +C +disjoint +disjoint$" || fail "cspace-overlap: expected star-C disjoint"

# cspace-bug: length = |S - H| + boundary from H to L + |L - G|.
bug=$("$bin/cspace-bug" star.scene --start -1050 -1050 --goal 1050 1050) || fail "cspace-bug star.scene"
echo "$bug" | grep -q "reached the goal" || fail "cspace-bug: goal not reached"
echo "$bug" | grep -q "1 hit, 1 leave" || fail "cspace-bug: expected one hit and one leave"
length=$(echo "$bug" | sed -n 's/^ *length \([^,]*\),.*/\1/p')
points=$(echo "$bug" | sed -n 's/^ *H1 (\([^,]*\), \([^)]*\))  L1 (\([^,]*\), \([^)]*\)).*/\1 \2 \3 \4/p')
awk -v length_="$length" -v points="$points" '
  function d(ax, ay, bx, by) { return sqrt((ax - bx) ^ 2 + (ay - by) ^ 2) }
  $1 == "obstacle" {
    split(points, p, " ")
    m = 0
    for (i = 3; i < NF; i += 2) { x[m] = $i; y[m] = $(i + 1); m++ }
    for (k = 0; k < m; k++) {
      if (h == "" || d(x[k], y[k], p[1], p[2]) < d(x[h], y[h], p[1], p[2])) h = k
      if (l == "" || d(x[k], y[k], p[3], p[4]) < d(x[l], y[l], p[3], p[4])) l = k
    }
    for (k = h; k != l; k = (k + 1) % m) up += d(x[k], y[k], x[(k + 1) % m], y[(k + 1) % m])
    for (k = h; k != l; k = (k + m - 1) % m) down += d(x[k], y[k], x[(k + m - 1) % m], y[(k + m - 1) % m])
    ends = d(-1050, -1050, x[h], y[h]) + d(x[l], y[l], 1050, 1050)
    ok = 0
    if ((length_ - ends - up) ^ 2 < (1e-8 * length_) ^ 2 || (length_ - ends - down) ^ 2 < (1e-8 * length_) ^ 2) ok = 1
    if (!ok) { printf "Bug length %s, expected %.10g or %.10g\n", length_, ends + up, ends + down; exit 1 }
  }' star.scene || fail "cspace-bug: length is not a boundary arc plus the two straight pieces"

# cspace-grid: the same plan as on the disk map.
awk 'BEGIN {
  print "type octile"; print "height 220"; print "width 220"; print "map"
  for (r = 0; r < 220; r++) {
    row = ""
    for (c = 0; c < 220; c++) {
      x0 = -1100 + 10 * c; y1 = 1100 - 10 * r
      px = (0 < x0) ? x0 : ((0 > x0 + 10) ? x0 + 10 : 0)
      py = (0 > y1) ? y1 : ((0 < y1 - 10) ? y1 - 10 : 0)
      row = row ((px * px + py * py < 1000000) ? "@" : ".")
    }
    print row
  }
}' >disk.map
plan() { "$bin/cspace-grid" plan "$1" "${@:2}" --start 5 5 --goal 214 214 | grep -E '^(cost|length|expansions):'; }
want=$(plan disk.map)
got=$(plan star.scene --cell 10)
[ -n "$want" ] && [ "$got" = "$want" ] || fail "cspace-grid: star plan '$got' differs from the disk map's '$want'"

# visgraph on 10,000 vertices: around the circle of radius r from distance d on opposite sides,
# 2 sqrt(d² - r²) + r (π - 2 acos(r / d)).
awk -v n=10000 -f "$star_awk" >star10k.scene
vis=$("$bin/visgraph" star10k.scene --start -1050 -1050 --goal 1050 1050 --engine graph --method reduced) || fail "visgraph star10k.scene"
got=$(echo "$vis" | sed -n 's/^length: //p')
awk -v got="$got" 'BEGIN {
  r = 1000; d = 1050 * sqrt(2); pi = atan2(0, -1)
  want = 2 * sqrt(d * d - r * r) + r * (pi - 2 * atan2(sqrt(d * d - r * r), r))
  if ((got - want) ^ 2 >= (1e-6 * want) ^ 2) { printf "visgraph length %s, circle %.10g\n", got, want; exit 1 }
}' || fail "visgraph: the path around the 10,000-vertex star is not the one around its circle"

[ "$failures" -eq 0 ] && echo "star with $n vertices: every app right"
[ "$failures" -eq 0 ]
