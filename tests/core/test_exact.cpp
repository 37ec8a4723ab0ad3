// SPDX-License-Identifier: MIT
#include <cspace/error.hpp>
#include <cspace/exact.hpp>
#include <cspace/scene.hpp>
#include <cspace/scene_io.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace cspace {
namespace {

TEST(Decimal, ParsesExactValues) {
  const Decimal d = Decimal::parse("-012.5000e-3");
  EXPECT_EQ(d.sign(), -1);
  EXPECT_EQ(d.digits(), "125");
  EXPECT_EQ(d.exponent(), -4);
  EXPECT_EQ(d.to_string(), "-0.0125");
  EXPECT_DOUBLE_EQ(d.to_double(), -0.0125);
  EXPECT_EQ(Decimal::parse("0.000"), Decimal());
  EXPECT_EQ(Decimal::parse("-0"), Decimal());
  EXPECT_EQ(Decimal::parse("+7"), Decimal(7));
  EXPECT_EQ(Decimal::parse(".5"), Decimal::parse("0.5"));
  EXPECT_EQ(Decimal::parse("5."), Decimal(5));
  EXPECT_EQ(Decimal::parse("1e308").to_string(), "1e308");
  EXPECT_EQ(Decimal::parse("1500").to_string(), "1500");
}

TEST(Decimal, TenthPlusTwoTenthsIsThreeTenthsUnlikeDouble) {
  // The reason the exact layer exists.
  ASSERT_NE(0.1 + 0.2, 0.3);
  EXPECT_EQ(Decimal::parse("0.1") + Decimal::parse("0.2"), Decimal::parse("0.3"));
}

TEST(Decimal, CoordinatesReadFromAFileKeepTheirExactValue) {
  // 0.1 and 0.2 from two coordinates, 0.3 from a third.
  const Scene scene = parse_scene("obstacle T 0.1 0 0.2 0 0.3 1\n");
  const auto& v = scene.obstacles.at(0).shape.outer.vertices;
  EXPECT_EQ(v[0].x + v[1].x, v[2].x);
  EXPECT_NE(v[0].x.to_double() + v[1].x.to_double(), v[2].x.to_double());
}

TEST(Decimal, ExactLayerDecidesTouchingWhereDoublesWouldOverlap) {
  // rect x = 0.1, w = 0.2 ends exactly at x = 0.3. In doubles 0.1 + 0.2 > 0.3, which would put
  // a start at x = 0.3 inside the rectangle; exactly, it is on the boundary and accepted.
  const Scene scene = parse_scene("rect R 0.1 0 0.2 1\nstart 0.3 0.5\n");
  EXPECT_EQ(check_placement(scene, scene.start->position), PlacementProblem::none);
  const Scene inside = parse_scene("rect R 0.1 0 0.2 1\n");
  EXPECT_EQ(check_placement(inside, {Decimal::parse("0.2999999999999999999999"), Decimal::parse("0.5")}),
            PlacementProblem::inside_obstacle);
}

TEST(Decimal, RejectsNonNumbersAndNonFiniteValues) {
  for (const char* bad : {"", "-", ".", "e5", "1e", "1e+", "0x10", "1,5", "abc", "1.2.3", "--1", "1 "}) {
    EXPECT_THROW(Decimal::parse(bad), InvalidArgument) << "'" << bad << "'";
  }
  for (const char* bad : {"nan", "NaN", "-inf", "Infinity", "+INF"}) {
    try {
      Decimal::parse(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("not a finite number"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(Decimal::parse("1e309"), InvalidArgument);
  EXPECT_THROW(Decimal::parse("1e999999999"), InvalidArgument);
  EXPECT_THROW(Decimal::from_double(std::nan("")), InvalidArgument);
}

TEST(Decimal, CoordinateRangeEndsExactlyAt1e100) {
  for (const char* in : {"0", "1e-300", "1e100", "-1e100", "10e99", "9.999999999999999999e99", "-123.5"}) {
    EXPECT_TRUE(within_coordinate_range(Decimal::parse(in))) << in;
  }
  for (const char* out : {"1.0000000000000000001e100", "-1.1e100", "2e100", "99e99", "1e101", "1e308"}) {
    EXPECT_FALSE(within_coordinate_range(Decimal::parse(out))) << out;
  }
}

TEST(Decimal, CompareOrdersExactly) {
  EXPECT_LT(Decimal::parse("0.3"), Decimal::parse("0.30000000000000000001"));
  EXPECT_LT(Decimal::parse("-2"), Decimal::parse("-1.99"));
  EXPECT_GT(Decimal::parse("10"), Decimal::parse("9.999"));
  EXPECT_EQ(compare(Decimal::parse("1.50"), Decimal::parse("15e-1")), 0);
  EXPECT_LT(Decimal(), Decimal::parse("1e-300"));
}

TEST(Decimal, FromDoubleIsTheExactBinaryValue) {
  const Decimal d = Decimal::from_double(0.1);
  EXPECT_EQ(d.to_string(), "0.1000000000000000055511151231257827021181583404541015625");
  EXPECT_EQ(d.to_double(), 0.1);
  EXPECT_EQ(Decimal::from_double(-1024.0), Decimal(-1024));
}

TEST(Decimal, RandomArithmeticAgreesWithIntegersAndRoundTripsAsText) {
  std::mt19937_64 rng(20261212);
  std::uniform_int_distribution<std::int64_t> mantissa(-1000000000, 1000000000);
  std::uniform_int_distribution<int> scale(-12, 12);
  for (int i = 0; i < 2000; ++i) {
    const std::int64_t ma = mantissa(rng), mb = mantissa(rng);
    const int e = scale(rng);
    // Same scale: a·10^e + b·10^e = (a + b)·10^e and the product has scale 2e.
    const Decimal a = Decimal::parse(std::to_string(ma) + "e" + std::to_string(e));
    const Decimal b = Decimal::parse(std::to_string(mb) + "e" + std::to_string(e));
    EXPECT_EQ(a + b, Decimal::parse(std::to_string(ma + mb) + "e" + std::to_string(e)));
    EXPECT_EQ(a - b, Decimal::parse(std::to_string(ma - mb) + "e" + std::to_string(e)));
    EXPECT_EQ((a + b) - b, a);
    EXPECT_EQ(a * b, Decimal::parse(std::to_string(ma * mb) + "e" + std::to_string(2 * e)));
    EXPECT_EQ(a * Decimal(3), a + a + a);
    EXPECT_EQ(compare(a, b) < 0, ma < mb);
    EXPECT_EQ(Decimal::parse(a.to_string()), a);
    const double x = std::ldexp(static_cast<double>(mantissa(rng)), scale(rng) * 5);
    const Decimal dx = Decimal::from_double(x);
    EXPECT_EQ(dx.to_double(), x);
    EXPECT_EQ(Decimal::parse(dx.to_string()), dx);
  }
}

}  // namespace
}  // namespace cspace
