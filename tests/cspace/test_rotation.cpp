// SPDX-License-Identifier: MIT
// Exact rotations against an independent high-precision angle (MPFR at 1,400 bits): the stated
// bound holds on every heading, near the axes included, and C-obstacles use the rotation the
// library describes.
#include <cspace/error.hpp>
#include <cspace/minkowski.hpp>

#include <gmpxx.h>
#include <mpfr.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace cspace {
namespace {

// An MPFR number with RAII.
class Big {
 public:
  Big() { mpfr_init2(v_, 1400); }  // enough for θ·π/180 mod 2π at |θ| up to 1e308
  Big(const Big&) = delete;
  Big& operator=(const Big&) = delete;
  ~Big() { mpfr_clear(v_); }
  mpfr_ptr get() { return v_; }

 private:
  mpfr_t v_;
};

// |angle of the rotation cspace used − requested angle| in radians, by MPFR, and the angle
// used minus the requested one as the library reports it (in radians, doubles).
struct Measured {
  double error;
};

Measured measure(double theta_degrees, const ExactRotation& r) {
  Big pi, requested, used, t, diff, two_pi;
  mpfr_const_pi(pi.get(), MPFR_RNDN);
  // requested = θ · π / 180 (θ is an exact double).
  mpfr_set_d(requested.get(), theta_degrees, MPFR_RNDN);
  mpfr_mul(requested.get(), requested.get(), pi.get(), MPFR_RNDN);
  mpfr_div_ui(requested.get(), requested.get(), 180, MPFR_RNDN);
  // used = q · π / 2 + 2 · atan(n / 2^40).
  mpfr_set_si(t.get(), static_cast<long>(r.half_tangent), MPFR_RNDN);
  mpfr_div_2ui(t.get(), t.get(), 40, MPFR_RNDN);
  mpfr_atan(used.get(), t.get(), MPFR_RNDN);
  mpfr_mul_ui(used.get(), used.get(), 2, MPFR_RNDN);
  Big quarter;
  mpfr_mul_ui(quarter.get(), pi.get(), static_cast<unsigned long>(r.quarter_turns), MPFR_RNDN);
  mpfr_div_ui(quarter.get(), quarter.get(), 2, MPFR_RNDN);
  mpfr_add(used.get(), used.get(), quarter.get(), MPFR_RNDN);
  // The difference modulo 2π, into (−π, π].
  mpfr_sub(diff.get(), used.get(), requested.get(), MPFR_RNDN);
  mpfr_mul_ui(two_pi.get(), pi.get(), 2, MPFR_RNDN);
  mpfr_remainder(diff.get(), diff.get(), two_pi.get(), MPFR_RNDN);
  return {std::fabs(mpfr_get_d(diff.get(), MPFR_RNDN))};
}

std::vector<double> headings() {
  std::vector<double> out;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> any(-720.0, 720.0);
  for (int i = 0; i < 10000; ++i) out.push_back(any(rng));
  // Next to every axis (and the diagonals), on both sides, down to 1e-12 degrees.
  for (double axis = -360.0; axis <= 720.0; axis += 45.0) {
    out.push_back(axis);
    for (double offset : {1e-12, 1e-11, 1e-9, 1e-7, 1e-5, 1e-3, 0.1}) {
      out.push_back(axis + offset);
      out.push_back(axis - offset);
    }
    out.push_back(std::nextafter(axis, 1e9));
    out.push_back(std::nextafter(axis, -1e9));
  }
  // Huge and tiny magnitudes.
  for (double v : {1e-300, -1e-300, 1e15 + 0.5, -3e17, 1e300}) out.push_back(v);
  return out;
}

TEST(Rotation, AngleErrorIsWithinTheStatedBoundOnEveryHeading) {
  const std::vector<double> all = headings();
  ASSERT_GE(all.size(), 10000u);
  double worst = 0.0;
  std::size_t exact = 0;
  for (double theta : all) {
    const ExactRotation r = exact_rotation(theta);
    ASSERT_GE(r.quarter_turns, 0);
    ASSERT_LE(r.quarter_turns, 3);
    ASSERT_LE(std::llabs(r.half_tangent), kHalfTangentDenominator / 2) << theta;
    const Measured m = measure(theta, r);
    worst = std::max(worst, m.error);
    EXPECT_LE(m.error, r.error_bound + 1e-60) << "heading " << theta;
    EXPECT_LE(r.error_bound, kRotationTolerance);
    if (r.error_bound == 0.0) {
      ++exact;
      // Claimed exact: only multiples of 90 degrees can be.
      EXPECT_EQ(std::remainder(theta, 90.0), 0.0) << theta;
    }
    // The reported actual heading describes the rotation used (to double accuracy).
    const double reported = std::fabs((r.actual_degrees - theta) * M_PI / 180.0);
    EXPECT_NEAR(reported, m.error, 1e-14 + 4e-16 * std::fabs(theta) * M_PI / 180.0) << theta;
  }
  // Every axis heading is exact; most others carry a real (non-zero) error.
  EXPECT_GE(exact, 13u);  // the multiples of 90 degrees among the axes
  EXPECT_GT(worst, kRotationTolerance / 20);  // the bound is not vacuous either
  std::printf("rotations: %zu headings, worst angle error %.3g rad (bound %.3g)\n", all.size(), worst,
              kRotationTolerance);
}

TEST(Rotation, QuarterTurnsAreExact) {
  const int expected[] = {0, 1, 2, 3, 0, 1, 2, 3};
  for (int k = -4; k < 4; ++k) {
    const ExactRotation r = exact_rotation(90.0 * k);
    EXPECT_EQ(r.error_bound, 0.0) << k;
    EXPECT_EQ(r.half_tangent, 0) << k;
    EXPECT_EQ(r.quarter_turns, expected[k + 4]) << k;
    EXPECT_EQ(r.actual_degrees, 90.0 * k);
  }
  EXPECT_THROW(exact_rotation(std::nan("")), InvalidArgument);
  EXPECT_THROW(exact_rotation(INFINITY), InvalidArgument);
}

// area(S ⊕ −R(θ)S) for the unit square S is 2 + 2(|cos θ| + |sin θ|) (mixed area). With the
// exact sine and cosine of the rotation the library describes, computed here by GMP from
// (q, n), the C-obstacle's area (exact, rounded once) must match to the last bits; a rotation
// off by 1e-12 rad would change it by about 1e-12.
TEST(Rotation, CObstaclesUseTheDescribedRotation) {
  const Polygon square{{{Decimal(0), Decimal(0)}, {Decimal(1), Decimal(0)}, {Decimal(1), Decimal(1)}, {Decimal(0), Decimal(1)}}};
  for (double theta : {1e-12, 0.00001, 89.99999, 30.0, 123.4, -45.0, 200.0 + 1e-9, 359.9999999}) {
    const ExactRotation r = exact_rotation(theta);
    const mpz_class m = mpz_class(1) << 40;
    const mpz_class n = static_cast<long>(r.half_tangent);
    const mpq_class d(m * m + n * n);
    mpq_class s = mpq_class(2 * n * m) / d, c = mpq_class(m * m - n * n) / d;
    for (int k = 0; k < r.quarter_turns; ++k) {
      const mpq_class next = c;
      c = -s;
      s = next;
    }
    ASSERT_EQ(s * s + c * c, 1) << theta;  // on the unit circle
    const mpq_class area = 2 + 2 * (abs(s) + abs(c));
    EXPECT_NEAR(cobstacle({square, {}}, square, theta).area(), area.get_d(), 4e-16 * area.get_d()) << theta;
  }
}

}  // namespace
}  // namespace cspace
