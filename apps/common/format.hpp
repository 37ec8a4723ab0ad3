// SPDX-License-Identifier: MIT
// Number formatting shared by the apps.
#pragma once

#include <cspace/exact.hpp>

#include <charconv>
#include <string>

namespace cspace::apps {

/// The shortest text that reads back as the same double: `4.5`, `0.1`, and
/// `1000000000.0000035` for a point 3.5e-6 from 1e9 (where ten significant digits would print
/// `1000000000` and hide the feature).
inline std::string shortest(double v) {
  char buf[400];
  const double a = v < 0 ? -v : v;
  // Plain digits for everyday magnitudes (2000000000, not 2e+09), scientific beyond them.
  const bool plain = a == 0 || (a >= 1e-5 && a < 1e16);
  const auto result = plain ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed)
                            : std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  return std::string(buf, result.ptr);
}

/// "(x, y)" with shortest().
inline std::string point_text(const Point2& p) { return "(" + shortest(p.x()) + ", " + shortest(p.y()) + ")"; }

}  // namespace cspace::apps
