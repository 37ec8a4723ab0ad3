# SPDX-License-Identifier: MIT
# Writes a star-shaped polygon of n vertices (alternately at radius 1000 and 900 around the
# origin, coordinates with six decimals) as a .scene, in bounds [-1100, 1100]^2; with rects=1
# also rectangle B over the star's tips near (1000, 0) and rectangle C just outside them.
#   awk -v n=1000000 -v rects=1 -f star.awk > star.scene
BEGIN {
  pi = atan2(0, -1)
  printf "bounds -1100 -1100 1100 1100\nobstacle star"
  for (k = 0; k < n; k++) {
    r = (k % 2) ? 900 : 1000
    a = 2 * pi * k / n
    printf " %.6f %.6f", r * cos(a), r * sin(a)
  }
  printf "\n"
  if (rects) printf "rect B 995 -1 10 2\nrect C 1001 10 5 5\n"
}
