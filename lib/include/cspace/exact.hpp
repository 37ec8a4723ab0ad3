// SPDX-License-Identifier: MIT
// The exact layer: decimal numbers kept exactly as written.
#pragma once

#include <cspace/export.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>

namespace cspace {

/// A point or vector in the plane, in world units, as a double. Used for drawing, FCL and
/// everything that is searched; exact decisions use ExactPoint2.
using Point2 = Eigen::Vector2d;

/// An exact decimal number: the rational value `±digits · 10^exponent` of a decimal text such
/// as `0.3`, `-12.5e-3` or `1e308`. Sums, differences and products are exact, so
/// `Decimal("0.1") + Decimal("0.2") == Decimal("0.3")` holds (it does not for doubles).
/// Every coordinate cspace reads is a Decimal; the geometry modules convert it to CGAL's exact
/// kernel without rounding. `to_double()` gives the nearest double (round-to-nearest-even).
///
/// Limits: the magnitude must be finite as a double (|x| < 1.8e308), the decimal exponent of
/// the text must lie within ±1000, and the value's last digit at most 1000 places after the
/// point (so `0.001e-999`, which is 1e-1002, is refused); parse() rejects anything else with
/// InvalidArgument. Then parse(x.to_string()) == x for every x parse() returns, and for sums and
/// differences of such values.
class CSPACE_EXPORT Decimal {
 public:
  /// Zero.
  Decimal() = default;
  /// The exact value of an integer.
  Decimal(std::int64_t value);  // NOLINT(google-explicit-constructor): integers are exact
  /// Parses decimal text: optional sign, digits with an optional point, optional exponent
  /// (`e` or `E`). Throws InvalidArgument naming the text on anything else (including `nan`,
  /// `inf`, hexadecimal, empty text, or a value beyond the double range).
  static Decimal parse(std::string_view text);
  /// The exact value of a finite double (every double is a finite decimal); throws
  /// InvalidArgument for NaN or infinity. `from_double(0.1)` is 0.1000000000000000055511…
  static Decimal from_double(double value);

  /// Nearest double.
  double to_double() const noexcept { return approx_; }
  /// Shortest text that parse() maps back to this exact value (plain notation when it is short,
  /// scientific otherwise). Round-trips exactly: `parse(x.to_string()) == x`.
  std::string to_string() const;
  /// -1, 0 or +1.
  int sign() const noexcept { return digits_.empty() ? 0 : (negative_ ? -1 : 1); }
  /// Significant digits without leading or trailing zeros ("" for zero).
  const std::string& digits() const noexcept { return digits_; }
  /// Decimal exponent of the last significant digit: value = ±digits · 10^exponent.
  std::int32_t exponent() const noexcept { return exponent_; }

  friend CSPACE_EXPORT Decimal operator+(const Decimal& a, const Decimal& b);
  friend CSPACE_EXPORT Decimal operator-(const Decimal& a, const Decimal& b);
  friend CSPACE_EXPORT Decimal operator*(const Decimal& a, const Decimal& b);
  friend CSPACE_EXPORT Decimal operator-(const Decimal& a);
  /// Exact three-way comparison: negative, zero or positive as a <, =, > b.
  friend CSPACE_EXPORT int compare(const Decimal& a, const Decimal& b);

  friend bool operator==(const Decimal& a, const Decimal& b) noexcept {
    return a.negative_ == b.negative_ && a.exponent_ == b.exponent_ && a.digits_ == b.digits_;
  }
  friend bool operator!=(const Decimal& a, const Decimal& b) noexcept { return !(a == b); }
  friend bool operator<(const Decimal& a, const Decimal& b) { return compare(a, b) < 0; }
  friend bool operator>(const Decimal& a, const Decimal& b) { return compare(a, b) > 0; }
  friend bool operator<=(const Decimal& a, const Decimal& b) { return compare(a, b) <= 0; }
  friend bool operator>=(const Decimal& a, const Decimal& b) { return compare(a, b) >= 0; }

 private:
  Decimal(bool negative, std::string digits, std::int32_t exponent);  // normalises

  bool negative_ = false;
  std::string digits_;  // canonical: no leading or trailing '0'; empty means zero
  std::int32_t exponent_ = 0;
  double approx_ = 0.0;
};

/// Writes `to_string()`.
CSPACE_EXPORT std::ostream& operator<<(std::ostream& os, const Decimal& d);

/// True when |d| <= 1e100, the largest coordinate magnitude cspace takes. Far beyond any
/// physical world, and small enough that squared distances, areas and the error bounds of the
/// double filters stay finite (coordinates near 1e308 would overflow to infinity). The readers
/// and validate() refuse coordinates beyond it with InvalidArgument or ParseError.
CSPACE_EXPORT bool within_coordinate_range(const Decimal& d);

/// Throws InvalidArgument naming `d` and the limit unless within_coordinate_range(d).
CSPACE_EXPORT void check_coordinate_range(const Decimal& d);

/// A point with exact decimal coordinates, in world units.
struct ExactPoint2 {
  Decimal x;  ///< abscissa
  Decimal y;  ///< ordinate

  /// Nearest double point.
  Point2 approx() const { return {x.to_double(), y.to_double()}; }
  friend bool operator==(const ExactPoint2& a, const ExactPoint2& b) noexcept {
    return a.x == b.x && a.y == b.y;
  }
  friend bool operator!=(const ExactPoint2& a, const ExactPoint2& b) noexcept {
    return !(a == b);
  }
};

}  // namespace cspace
