// SPDX-License-Identifier: MIT
// Decimal: exact decimal arithmetic on canonical digit strings, with GMP doing the big-integer
// work so no arithmetic is written by hand.
#include <cspace/error.hpp>
#include <cspace/exact.hpp>

#include "detail/text.hpp"

#include <gmpxx.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <ostream>

namespace cspace {
namespace {

// Limits that keep a hostile input from asking for a 10^(10^9) intermediate.
constexpr long kMaxTextExponent = 1000;
constexpr long kMaxExponent = 100000;

using detail::quoted;

bool equals_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) != b[i]) return false;
  }
  return true;
}

bool names_non_finite(std::string_view text) {
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) text.remove_prefix(1);
  return equals_ignoring_case(text, "nan") || equals_ignoring_case(text, "inf") ||
         equals_ignoring_case(text, "infinity");
}

// value = sign * magnitude * 10^exponent, for GMP arithmetic.
struct Scaled {
  mpz_class value;
  long exponent;
};

Scaled to_scaled(const Decimal& d) {
  Scaled s{0, d.exponent()};
  if (!d.digits().empty()) s.value.set_str(d.digits(), 10);
  if (d.sign() < 0) s.value = -s.value;
  return s;
}

mpz_class power_of_ten(unsigned long n) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, n);
  return p;
}

}  // namespace

// Through the unsigned magnitude, so INT64_MIN is handled.
std::string magnitude_digits(std::int64_t value) {
  return std::to_string(value < 0 ? 0 - static_cast<std::uint64_t>(value)
                                  : static_cast<std::uint64_t>(value));
}

Decimal::Decimal(std::int64_t value) : Decimal(value < 0, magnitude_digits(value), 0) {}

Decimal::Decimal(bool negative, std::string digits, std::int32_t exponent) {
  std::size_t first = digits.find_first_not_of('0');
  if (first == std::string::npos) return;  // zero
  std::size_t last = digits.find_last_not_of('0');
  const long shifted = static_cast<long>(exponent) + static_cast<long>(digits.size() - 1 - last);
  if (shifted > kMaxExponent || shifted < -kMaxExponent) {
    throw InvalidArgument("decimal exponent out of range");
  }
  negative_ = negative;
  digits_ = digits.substr(first, last - first + 1);
  exponent_ = static_cast<std::int32_t>(shifted);
  const std::string text = (negative_ ? "-" : "") + digits_ + "e" + std::to_string(exponent_);
  approx_ = std::strtod(text.c_str(), nullptr);  // glibc rounds correctly
}

Decimal Decimal::parse(std::string_view text) {
  if (names_non_finite(text)) {
    throw InvalidArgument(quoted(text) + " is not a finite number");
  }
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  std::string digits;
  long point_shift = 0;
  bool any_digit = false;
  for (; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])); ++i) {
    digits.push_back(text[i]);
    any_digit = true;
  }
  if (i < text.size() && text[i] == '.') {
    for (++i; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])); ++i) {
      digits.push_back(text[i]);
      --point_shift;
      any_digit = true;
    }
  }
  if (!any_digit) throw InvalidArgument(quoted(text) + " is not a number");
  long exponent = 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) exp_negative = text[i++] == '-';
    bool any_exp_digit = false;
    for (; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])); ++i) {
      any_exp_digit = true;
      if (exponent <= kMaxTextExponent) exponent = exponent * 10 + (text[i] - '0');
    }
    if (!any_exp_digit) throw InvalidArgument(quoted(text) + " is not a number");
    if (exponent > kMaxTextExponent) {
      throw InvalidArgument(quoted(text) + " has an exponent beyond ±" +
                            std::to_string(kMaxTextExponent));
    }
    if (exp_negative) exponent = -exponent;
  }
  if (i != text.size()) throw InvalidArgument(quoted(text) + " is not a number");
  Decimal d(negative, std::move(digits), static_cast<std::int32_t>(exponent + point_shift));
  if (!std::isfinite(d.approx_)) {
    throw InvalidArgument(quoted(text) + " is beyond the double range (about ±1.8e308)");
  }
  // The value's last digit may sit at most 1000 places after the point, so to_string() never
  // writes what parse() refuses ("0.001e-999" is 1e-1002), and nor do sums and differences of
  // what was read (a rectangle's width recovered from its corners).
  if (d.sign() != 0 && d.exponent_ < -kMaxTextExponent) {
    throw InvalidArgument(quoted(text) + " has digits beyond the " + std::to_string(kMaxTextExponent) +
                          "th decimal place (cspace reads decimals down to 1e-" + std::to_string(kMaxTextExponent) + ")");
  }
  return d;
}

Decimal Decimal::from_double(double value) {
  if (!std::isfinite(value)) throw InvalidArgument("NaN or infinity is not a finite number");
  if (value == 0.0) return {};
  int e2 = 0;
  const double mantissa = std::frexp(std::fabs(value), &e2);  // value = m · 2^e2, m in [0.5, 1)
  // 53 bits of mantissa as an integer: value = M · 2^(e2 - 53).
  mpz_class m(std::ldexp(mantissa, 53));
  long e = e2 - 53;
  std::int32_t exponent = 0;
  if (e >= 0) {
    mpz_mul_2exp(m.get_mpz_t(), m.get_mpz_t(), static_cast<unsigned long>(e));
  } else {
    // M · 2^e = M · 5^(-e) · 10^e
    mpz_class five;
    mpz_ui_pow_ui(five.get_mpz_t(), 5, static_cast<unsigned long>(-e));
    m *= five;
    exponent = static_cast<std::int32_t>(e);
  }
  return Decimal(value < 0, m.get_str(10), exponent);
}

std::string Decimal::to_string() const {
  if (digits_.empty()) return "0";
  const std::string sign = negative_ ? "-" : "";
  const long n = static_cast<long>(digits_.size());
  const long lead = n + exponent_;  // position of the decimal point after the leading digit run
  if (exponent_ >= 0 && lead <= 21) return sign + digits_ + std::string(exponent_, '0');
  if (exponent_ < 0 && lead > 0) {
    return sign + digits_.substr(0, lead) + "." + digits_.substr(lead);
  }
  if (exponent_ < 0 && lead > -6) return sign + "0." + std::string(-lead, '0') + digits_;
  std::string mantissa = digits_.substr(0, 1);
  if (n > 1) mantissa += "." + digits_.substr(1);
  return sign + mantissa + "e" + std::to_string(lead - 1);
}

int compare(const Decimal& a, const Decimal& b) {
  if (a.sign() != b.sign()) return a.sign() < b.sign() ? -1 : 1;
  if (a.sign() == 0) return 0;
  // Same sign: compare magnitudes, then flip for negatives.
  const long lead_a = static_cast<long>(a.digits_.size()) + a.exponent_;
  const long lead_b = static_cast<long>(b.digits_.size()) + b.exponent_;
  int magnitude = 0;
  if (lead_a != lead_b) {
    magnitude = lead_a < lead_b ? -1 : 1;
  } else {
    // Same leading position: digit strings compare lexicographically, a prefix is smaller.
    const int c = a.digits_.compare(b.digits_);
    magnitude = c < 0 ? -1 : (c > 0 ? 1 : 0);
  }
  return a.negative_ ? -magnitude : magnitude;
}

Decimal operator+(const Decimal& a, const Decimal& b) {
  if (a.sign() == 0) return b;
  if (b.sign() == 0) return a;
  Scaled x = to_scaled(a);
  Scaled y = to_scaled(b);
  const long e = std::min(x.exponent, y.exponent);
  x.value *= power_of_ten(static_cast<unsigned long>(x.exponent - e));
  y.value *= power_of_ten(static_cast<unsigned long>(y.exponent - e));
  mpz_class sum = x.value + y.value;
  const bool negative = sgn(sum) < 0;
  if (negative) sum = -sum;
  return Decimal(negative, sum.get_str(10), static_cast<std::int32_t>(e));
}

Decimal operator-(const Decimal& a) {
  Decimal r = a;
  if (r.sign() != 0) {
    r.negative_ = !r.negative_;
    r.approx_ = -r.approx_;
  }
  return r;
}

Decimal operator-(const Decimal& a, const Decimal& b) { return a + (-b); }

Decimal operator*(const Decimal& a, const Decimal& b) {
  if (a.sign() == 0 || b.sign() == 0) return {};
  mpz_class x(a.digits_, 10);
  mpz_class y(b.digits_, 10);
  mpz_class product = x * y;
  const long e = static_cast<long>(a.exponent_) + b.exponent_;
  if (e > kMaxExponent || e < -kMaxExponent) throw InvalidArgument("decimal exponent out of range");
  return Decimal(a.negative_ != b.negative_, product.get_str(10), static_cast<std::int32_t>(e));
}

std::ostream& operator<<(std::ostream& os, const Decimal& d) { return os << d.to_string(); }

bool within_coordinate_range(const Decimal& d) {
  // |d| = digits · 10^e lies in [10^(k - 1 + e), 10^(k + e)) for k digits, and the digits have
  // no leading zero: at most 1e100 means k - 1 + e < 100, or the digits "1" exactly at 1e100.
  if (d.sign() == 0) return true;
  const std::int64_t top = static_cast<std::int64_t>(d.digits().size()) - 1 + d.exponent();
  return top < 100 || (top == 100 && d.digits() == "1");
}

void check_coordinate_range(const Decimal& d) {
  if (!within_coordinate_range(d)) {
    throw InvalidArgument(d.to_string() + " is too large: cspace takes coordinates up to ±1e100");
  }
}

}  // namespace cspace
