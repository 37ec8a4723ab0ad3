// SPDX-License-Identifier: MIT
// The doubles the library reports: nearest to the exact values. Expected values come from
// Python's decimal module at 80 digits (an evaluation that shares nothing with MPFR).
#include "detail/cgal.hpp"
#include "detail/rational.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace cspace::detail {
namespace {

TEST(Rounding, SumsOfSquareRootsAreTheNearestDouble) {
  EXPECT_EQ(nearest_root_sum({{1, 2}}), 1.4142135623730951);
  EXPECT_EQ(nearest_root_sum({{1, mpq_class("9252/100")}}), 9.61873172512884);
  std::vector<RootTerm> many;
  for (int k = 1; k <= 1000; ++k) many.push_back({1, k});
  EXPECT_EQ(nearest_root_sum(many), 21097.455887480737);
  // 3/2·√2 + √(1/9): an irrational part and a rational one.
  EXPECT_EQ(nearest_root_sum({{mpq_class(3, 2), 2}, {1, mpq_class(1, 9)}}), 2.454653676892976);
  // 7·√2·1e-6 as √(98e-12): a tiny irrational term.
  EXPECT_EQ(nearest_root_sum({{1, mpq_class("98/1000000000000")}}), 9.899494936611665e-06);
  EXPECT_EQ(nearest_root_sum({}), 0.0);
  EXPECT_EQ(nearest_root_sum({{0, 2}, {5, 0}}), 0.0);
}

TEST(Rounding, RationalSumsAreExactAndTiesGoToEven) {
  // √(1/9) + √(4/9) = 1 exactly, though neither term is a binary fraction.
  EXPECT_EQ(nearest_root_sum({{1, mpq_class(1, 9)}, {1, mpq_class(4, 9)}}), 1.0);
  // A 3-4-5 segment scaled by 1/3: 5/3.
  EXPECT_EQ(nearest_root_sum({{1, mpq_class(25, 9)}}), 1.6666666666666667);
  // 1 + 2^-53 lies halfway between 1 and the next double: ties to even gives 1; 1 + 3·2^-53
  // lies halfway between 1 + 2^-52 and 1 + 2^-51, and goes to the even one, 1 + 2^-51.
  mpq_class half_ulp(1);
  mpq_div_2exp(half_ulp.get_mpq_t(), half_ulp.get_mpq_t(), 53);
  const mpq_class a = 1 + half_ulp, b = 1 + 3 * half_ulp;
  EXPECT_EQ(nearest_root_sum({{1, a * a}}), 1.0);
  EXPECT_EQ(nearest_root_sum({{1, b * b}}), 1.0 + std::ldexp(1.0, -51));
}

TEST(Rounding, ExactNumbersRoundToNearest) {
  // 0.48125 computed as an intersection (3/10 + 6/10 · 29/96), where an interval midpoint is
  // an ulp off.
  const FT y = FT(3) / 10 + FT(6) / 10 * (FT(29) / 96);
  EXPECT_EQ(nearest_double(y), 0.48125);
  EXPECT_EQ(nearest_double(FT(1) / 3), 1.0 / 3.0);
  EXPECT_EQ(to_point2(CPoint(FT(3), FT(1) / 10)), Point2(3.0, 0.1));
}

}  // namespace
}  // namespace cspace::detail
