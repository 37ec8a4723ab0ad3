// SPDX-License-Identifier: MIT
// Random test polygons with exact decimal coordinates (fixed seeds at the call sites).
#pragma once

#include <cspace/polygon.hpp>

#include <cmath>
#include <cstdio>
#include <random>

namespace cspace::test {

/// A decimal with `places` digits after the point, nearest to `value`.
inline Decimal decimal(double value, int places = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", places, value);
  return Decimal::parse(buf);
}

/// A star-shaped polygon around (cx, cy): `n` vertices at increasing angles, radii in
/// [rmin, rmax] (non-convex when the radii vary). Regenerates until find_defect() accepts it.
inline Polygon random_star(std::mt19937_64& rng, double cx, double cy, int n, double rmin, double rmax) {
  std::uniform_real_distribution<double> radius(rmin, rmax);
  std::uniform_real_distribution<double> jitter(0.1, 0.9);
  constexpr double kTwoPi = 6.283185307179586;
  while (true) {
    Polygon p;
    for (int i = 0; i < n; ++i) {
      const double angle = (i + jitter(rng)) * kTwoPi / n;
      const double r = radius(rng);
      p.vertices.push_back({decimal(cx + r * std::cos(angle)), decimal(cy + r * std::sin(angle))});
    }
    if (!find_defect(p)) return p;
  }
}

/// A convex polygon: the star with equal radii is convex for n >= 3.
inline Polygon random_convex(std::mt19937_64& rng, double cx, double cy, int n, double r) {
  while (true) {
    Polygon p = random_star(rng, cx, cy, n, r, r);
    // Rounding can dent a nearly straight vertex inward; keep only convex results.
    bool convex = true;
    const std::size_t m = p.vertices.size();
    for (std::size_t i = 0; i < m && convex; ++i) {
      const ExactPoint2& a = p.vertices[i];
      const ExactPoint2& b = p.vertices[(i + 1) % m];
      const ExactPoint2& c = p.vertices[(i + 2) % m];
      convex = ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)).sign() > 0;
    }
    if (convex) return p;
  }
}

}  // namespace cspace::test
