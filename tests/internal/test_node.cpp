// SPDX-License-Identifier: MIT
// The exact stages of the orientation predicate against plain rational arithmetic (GMP mpq),
// on the inputs each stage is for: exact doubles far apart in magnitude (expansions), decimals
// and rationals (integer products), and exactly collinear triples of both kinds.
#include "boundary/node.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace cspace::detail {
namespace {

int rational_orientation(const CPoint& a, const CPoint& b, const CPoint& c) {
  const mpq_class ax = CGAL::exact(a.x()), ay = CGAL::exact(a.y()), bx = CGAL::exact(b.x()), by = CGAL::exact(b.y()),
                  cx = CGAL::exact(c.x()), cy = CGAL::exact(c.y());
  return sgn((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
}

TEST(ExactNode, OrientationStagesAgreeWithRationals) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-90, 90), small(-20, 20), kind(0, 3);
  int counts[3] = {0, 0, 0};
  int expansion = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    CPoint p[3];
    const int k = kind(rng);
    for (CPoint& q : p) {
      if (k == 0) {
        // Exact doubles of wildly different magnitudes (the expansion stage).
        q = CPoint(std::ldexp(unit(rng), exponent(rng)), std::ldexp(unit(rng), exponent(rng)));
      } else if (k == 1) {
        // Decimals with one or two places (integers over a power of ten).
        q = CPoint(FT(small(rng)) / 10, FT(small(rng)) / 100);
      } else {
        // Rationals with unrelated denominators.
        q = CPoint(FT(small(rng)) / (3 + trial % 7), FT(small(rng)) / (11 + trial % 5));
      }
    }
    if (k == 3) {
      // Exactly collinear: the third point on the line through the first two.
      const FT t = FT(small(rng)) / 7;
      p[2] = CPoint(p[0].x() + t * (p[1].x() - p[0].x()), p[0].y() + t * (p[1].y() - p[0].y()));
    }
    const ExactNode a = make_node(p[0]), b = make_node(p[1]), c = make_node(p[2]);
    expansion += a.doubles_exact && b.doubles_exact && c.doubles_exact;
    const int expected = rational_orientation(p[0], p[1], p[2]);
    ASSERT_EQ(exact_orientation(a, b, c), expected) << trial << ": " << p[0] << " / " << p[1] << " / " << p[2];
    ++counts[expected + 1];
  }
  EXPECT_GT(counts[1], 3000);  // collinear triples were tested
  EXPECT_GT(counts[0], 3000);
  EXPECT_GT(counts[2], 3000);
  EXPECT_GT(expansion, 4000);  // the expansion stage ran on many of them
}

TEST(ExactNode, NodesKeepTheExactValueInEveryForm) {
  const CPoint p(FT(1) / 3, FT(-5) / 4);
  const ExactNode n = make_node(p);
  EXPECT_FALSE(n.doubles_exact);
  mpq_class x(n.X, n.D), y(n.Y, n.D);
  x.canonicalize();
  y.canonicalize();
  EXPECT_EQ(x, CGAL::exact(p.x()));
  EXPECT_EQ(y, CGAL::exact(p.y()));
  EXPECT_EQ(n.D, 12);
  EXPECT_LE(std::fabs(n.x - 1.0 / 3), n.err);
  const ExactNode d = make_node(CPoint(0.25, -3.0));
  EXPECT_TRUE(d.doubles_exact);
  EXPECT_EQ(d.err, 0.0);
  // Tiny exact doubles are left to the integer stage (their products could underflow).
  EXPECT_FALSE(make_node(CPoint(1e-200, 1.0)).doubles_exact);
  EXPECT_EQ(exact_compare_xy(make_node(CPoint(FT(1) / 3, 0)), make_node(CPoint(FT(1) / 3, 1))), -1);
}

}  // namespace
}  // namespace cspace::detail
