// SPDX-License-Identifier: MIT
// Number formatting shared by the apps. One rule for every number an app prints as text:
// the shortest text that reads back as the same double (coordinates, lengths, areas, costs,
// bounds, degrees); measured times are first rounded to the microsecond and shown in
// milliseconds by the same rule ("1.234 ms"). The values themselves are the doubles nearest the
// exact results (the library rounds exact values to nearest before they reach an app).
#pragma once

#include <cspace/exact.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace cspace::apps {

/// The p-quantile (0 <= p <= 1) of sorted, non-empty values, interpolating linearly between the
/// two nearest (the median of an even count is the mean of the middle two).
inline double quantile(const std::vector<double>& sorted, double p) {
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

/// The shortest text that reads back as the same double: `4.5`, `0.1`, and
/// `1000000000.0000035` for a point 3.5e-6 from 1e9 (where ten significant digits would print
/// `1000000000` and hide the feature).
inline std::string shortest(double v) {
  if (v == 0) return "0";  // and not "-0"
  char buf[400];
  const double a = v < 0 ? -v : v;
  // Plain digits for everyday magnitudes (2000000000, not 2e+09), scientific beyond them.
  const bool plain = a == 0 || (a >= 1e-5 && a < 1e16);
  const auto result = plain ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed)
                            : std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  return std::string(buf, result.ptr);
}

/// A measured time in seconds as milliseconds, rounded to the microsecond: "12.345 ms".
inline std::string milliseconds(double seconds) {
  return shortest(std::round(seconds * 1e6) / 1e3) + " ms";
}

/// "(x, y)" with shortest().
inline std::string point_text(const Point2& p) { return "(" + shortest(p.x()) + ", " + shortest(p.y()) + ")"; }

}  // namespace cspace::apps
