// SPDX-License-Identifier: MIT
#include <cspace/error.hpp>
#include <cspace/minkowski.hpp>
#include <cspace/scene_io.hpp>

#include "random_polygons.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace cspace {
namespace {

using test::decimal;

ExactPoint2 pt(const char* x, const char* y) { return {Decimal::parse(x), Decimal::parse(y)}; }

bool same_region(const Region& a, const Region& b) {
  return a.subtracted(b).empty() && b.subtracted(a).empty();
}

// Convex hull by Andrew's monotone chain with exact Decimal cross products: an oracle that
// shares no code with the library's hull.
Polygon exact_hull(std::vector<ExactPoint2> points) {
  std::sort(points.begin(), points.end(), [](const ExactPoint2& a, const ExactPoint2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  auto cross = [](const ExactPoint2& o, const ExactPoint2& a, const ExactPoint2& b) {
    return ((a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x)).sign();
  };
  std::vector<ExactPoint2> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return Polygon{hull};
}

Polygon vertex_sums_hull(const Polygon& a, const Polygon& b) {
  std::vector<ExactPoint2> sums;
  for (const auto& p : a.vertices) {
    for (const auto& q : b.vertices) sums.push_back({p.x + q.x, p.y + q.y});
  }
  return exact_hull(sums);
}

// Twice the mixed area V(A, B) of convex counter-clockwise polygons: for each edge (dx, dy)
// of B, the support of A in the outward normal direction (dy, -dx), which carries the edge
// length, so no square roots are needed.
Decimal twice_mixed_area(const Polygon& a, const Polygon& b) {
  Decimal sum;
  const std::size_t n = b.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Decimal dx = b.vertices[(i + 1) % n].x - b.vertices[i].x;
    const Decimal dy = b.vertices[(i + 1) % n].y - b.vertices[i].y;
    Decimal best;
    bool first = true;
    for (const auto& p : a.vertices) {
      const Decimal h = p.x * dy - p.y * dx;
      if (first || h > best) best = h;
      first = false;
    }
    sum = sum + best;
  }
  return sum;
}

TEST(Minkowski, ConvexSumsAreTheHullOfVertexSumsByEveryMethod) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 60; ++trial) {
    const Polygon a = test::random_convex(rng, 0, 0, 3 + trial % 7, 2.0);
    const Polygon b = test::random_convex(rng, 5, -1, 3 + trial % 5, 0.7);
    const Region oracle(vertex_sums_hull(a, b));
    for (auto method : {MinkowskiMethod::automatic, MinkowskiMethod::reduced_convolution,
                        MinkowskiMethod::full_convolution, MinkowskiMethod::convex_pieces}) {
      EXPECT_TRUE(same_region(minkowski_sum({a, {}}, {b, {}}, method), oracle)) << trial;
    }
    // Orientation of the inputs does not matter.
    EXPECT_TRUE(same_region(minkowski_sum({reversed(a), {}}, {reversed(b), {}}), oracle));
  }
}

TEST(Minkowski, ConvexAreaIsAreaPlusAreaPlusTwiceMixedArea) {
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 60; ++trial) {
    const Polygon a = test::random_convex(rng, 1, 2, 3 + trial % 9, 1.5);
    const Polygon b = test::random_convex(rng, -3, 0, 3 + trial % 4, 0.6);
    // area(A ⊕ B) = area(A) + area(B) + 2 V(A, B), all twice-areas exact as decimals.
    const Decimal expected2 = twice_signed_area(a) + twice_signed_area(b) + Decimal(2) * twice_mixed_area(a, b);
    const double sum_area = minkowski_sum({a, {}}, {b, {}}).area();
    EXPECT_NEAR(sum_area, expected2.to_double() / 2.0, 1e-12 * expected2.to_double()) << trial;
  }
}

TEST(Minkowski, NonConvexSumsAgreeAcrossMethods) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 40; ++trial) {
    const Polygon a = test::random_star(rng, 0, 0, 6 + trial % 10, 0.5, 3.0);
    const Polygon b = test::random_star(rng, 0, 0, 3 + trial % 6, 0.2, 1.0);
    const Region reduced = minkowski_sum({a, {}}, {b, {}}, MinkowskiMethod::reduced_convolution);
    EXPECT_TRUE(same_region(reduced, minkowski_sum({a, {}}, {b, {}}, MinkowskiMethod::full_convolution))) << trial;
    EXPECT_TRUE(same_region(reduced, minkowski_sum({a, {}}, {b, {}}, MinkowskiMethod::convex_pieces))) << trial;
  }
}

TEST(Minkowski, HolesSurviveAndAgreeAcrossMethods) {
  // A 10 x 10 frame with a 6 x 6 hole, plus a small robot: the hole shrinks but stays.
  const Polygon outer{{pt("0", "0"), pt("10", "0"), pt("10", "10"), pt("0", "10")}};
  const Polygon hole{{pt("2", "2"), pt("2", "8"), pt("8", "8"), pt("8", "2")}};
  const Polygon robot{{pt("-0.5", "-0.5"), pt("0.5", "-0.5"), pt("0.5", "0.5"), pt("-0.5", "0.5")}};
  const PolygonWithHoles frame{outer, {hole}};
  const Region automatic = minkowski_sum(frame, {robot, {}});
  ASSERT_EQ(automatic.components(), 1u);
  ASSERT_EQ(automatic.polygons()[0].holes.size(), 1u);
  EXPECT_DOUBLE_EQ(automatic.area(), 11.0 * 11.0 - 5.0 * 5.0);
  EXPECT_TRUE(same_region(automatic, minkowski_sum(frame, {robot, {}}, MinkowskiMethod::reduced_convolution)));
  EXPECT_THROW(minkowski_sum(frame, {robot, {}}, MinkowskiMethod::full_convolution), InvalidArgument);
  // A robot larger than the hole fills it.
  const Polygon big{{pt("-3.5", "-3.5"), pt("3.5", "-3.5"), pt("3.5", "3.5"), pt("-3.5", "3.5")}};
  EXPECT_TRUE(minkowski_sum(frame, {big, {}}).polygons()[0].holes.empty());

  // Random frames with star-shaped holes and non-convex robots: reduced convolution (CGAL's
  // default) against the union of convex pieces.
  std::mt19937_64 rng(4);
  int holes_kept = 0;
  for (int trial = 0; trial < 25; ++trial) {
    const Polygon h = reversed(test::random_star(rng, 5, 5, 5 + trial % 6, 1.5, 3.5));
    const Polygon r = test::random_star(rng, 0, 0, 3 + trial % 5, 0.1, 0.6);
    const PolygonWithHoles a{outer, {h}};
    const Region pieces = minkowski_sum(a, {r, {}}, MinkowskiMethod::convex_pieces);
    const Region reduced = minkowski_sum(a, {r, {}}, MinkowskiMethod::reduced_convolution);
    EXPECT_TRUE(same_region(pieces, reduced)) << trial << ": areas " << pieces.area() << " vs " << reduced.area();
    holes_kept += !pieces.polygons()[0].holes.empty();
  }
  EXPECT_GT(holes_kept, 10);  // the test exercises sums that keep holes
}

TEST(Minkowski, RotatedCObstaclesHaveTheMixedArea) {
  // Unit square S against the same square rotated by θ: area(S ⊕ −R(θ)S) = 2 + 2 V(S, R(θ)S)
  // with mixed area V = |cos θ| + |sin θ|, which checks the exact rotation end to end.
  const Polygon square{{pt("0", "0"), pt("1", "0"), pt("1", "1"), pt("0", "1")}};
  for (double theta : {0.0, 30.0, 45.0, 90.0, 123.4}) {
    const double t = theta * M_PI / 180.0;
    const double expected = 2.0 + 2.0 * (std::fabs(std::cos(t)) + std::fabs(std::sin(t)));
    EXPECT_NEAR(cobstacle({square, {}}, square, theta).area(), expected, 1e-8) << theta;
  }
  EXPECT_FALSE(same_region(cobstacle({square, {}}, square, 30.0), cobstacle({square, {}}, square, 0.0)));
}

TEST(Minkowski, CObstacleIsObstaclePlusReflectedRobot) {
  // A = [3,4] x [3,7], R = the 1 x 0.5 box centred on its reference point: Q = [2.5,4.5] x [2.75,7.25].
  const Scene box = read_scene_file(std::string(CSPACE_DATA_DIR) + "/robots/box.scene");
  const Polygon a = make_rectangle(Decimal(3), Decimal(3), Decimal(1), Decimal(4));
  const Region q = cobstacle({a, {}}, box.robot->shape);
  const ExactBox2 expected{pt("2.5", "2.75"), pt("4.5", "7.25")};
  EXPECT_TRUE(same_region(q, Region::box(expected)));
  // At 90 degrees the box stands upright: Q = [2.75,4.25] x [2.5,7.5].
  EXPECT_TRUE(same_region(cobstacle({a, {}}, box.robot->shape, 90.0),
                          Region::box({pt("2.75", "2.5"), pt("4.25", "7.5")})));
  // A robot whose reference point is off its body: Q shifts the other way.
  const Polygon offset{{pt("1", "0"), pt("2", "0"), pt("2", "1"), pt("1", "1")}};
  EXPECT_TRUE(same_region(cobstacle({a, {}}, offset), Region::box({pt("1", "2"), pt("3", "7")})));
  // A point robot: Q = A.
  EXPECT_TRUE(same_region(cobstacle({a, {}}, Polygon{}), Region(a)));
}

TEST(Minkowski, LShapedRobotDiffersFromItsBoundingBox) {
  const Scene l = read_scene_file(std::string(CSPACE_DATA_DIR) + "/robots/l-shape.scene");
  const Polygon& robot = l.robot->shape;
  const Polygon bbox = make_rectangle(Decimal(0), Decimal(0), Decimal(1), Decimal(1));
  const Polygon a = make_rectangle(Decimal(3), Decimal(3), Decimal(2), Decimal(2));
  const Region q_l = cobstacle({a, {}}, robot);
  const Region q_box = cobstacle({a, {}}, bbox);
  // Q for the box is [2,5]² (area 9). The L, reference point at its corner, leaves out the
  // 0.6 x 0.6 square [2, 2.6)²: there the obstacle would sit in the L's cut-away corner.
  EXPECT_DOUBLE_EQ(q_box.area(), 9.0);
  EXPECT_DOUBLE_EQ(q_l.area(), 9.0 - 0.6 * 0.6);
  // Reference point at (2.5, 2.5): the box reaches [2.5,3.5]² and meets A; the L leaves its
  // corner [2.9,3.5]² empty, where A's corner (3, 3) lies, and meets A nowhere else.
  const Region at = Region::box({pt("2.45", "2.45"), pt("2.55", "2.55")});
  EXPECT_EQ(relate(q_box, at).contact, Contact::overlapping);
  EXPECT_EQ(relate(q_l, at).contact, Contact::disjoint);
}

TEST(Minkowski, FreeSpaceIsShrunkBoundsMinusCObstacles) {
  const Scene box = read_scene_file(std::string(CSPACE_DATA_DIR) + "/robots/box.scene");
  const Scene s = parse_scene("bounds 0 0 10 10\nrect A 4 4 2 2\n");
  // Shrunk bounds [0.5, 9.5] x [0.25, 9.75] = 85.5; Q_A = [3.5, 6.5] x [3.75, 6.25] = 7.5.
  const Region free = free_space(s, box.robot->shape);
  EXPECT_DOUBLE_EQ(free.area(), 85.5 - 7.5);
  ASSERT_EQ(free.components(), 1u);
  EXPECT_EQ(free.polygons()[0].holes.size(), 1u);
  // An enclosure equal to the bounds erodes to the same shrunk box.
  const Scene e = parse_scene("enclosure 0 0 10 0 10 10 0 10\nrect A 4 4 2 2\n");
  EXPECT_TRUE(same_region(free_space(e, box.robot->shape), free));
  // A non-convex enclosure: an L-shaped room, eroded by the box robot.
  const Scene room = parse_scene("enclosure 0 0 4 0 4 1 1 1 1 4 0 4\n");
  // Horizontal arm [0.5,3.5] x [0.25,0.75] and vertical arm [0.5,0.5]... the 1-wide vertical
  // arm holds the 1-wide robot only with zero clearance: a segment, which regularisation drops.
  EXPECT_DOUBLE_EQ(free_space(room, box.robot->shape).area(), 3.0 * 0.5);
  EXPECT_DOUBLE_EQ(free_space(room, box.robot->shape, 90.0).area(), 0.5 * 3.0);
  EXPECT_DOUBLE_EQ(free_space(room, Polygon{}).area(), 7.0);
  EXPECT_THROW(free_space(parse_scene("rect A 0 0 1 1\n"), Polygon{}), InvalidArgument);
  // Disjoint obstacles strictly inside the bounds take a shortcut (the box with the obstacles
  // as holes, no Boolean operation); it must agree with the general subtraction.
  std::mt19937_64 rng(9);
  Scene stars = parse_scene("bounds 0 0 30 30\n");
  for (int i = 0; i < 25; ++i) {
    stars.obstacles.push_back({"S" + std::to_string(i), {test::random_star(rng, 3 + 6 * (i % 5), 3 + 6 * (i / 5), 7, 0.5, 2.5), {}}});
  }
  std::vector<Region> each;
  for (const Obstacle& o : stars.obstacles) each.push_back(Region(o.shape));
  const Region general = Region::box(*stars.bounds).subtracted(Region::union_of(each));
  EXPECT_TRUE(same_region(free_space(stars, Polygon{}), general));
  EXPECT_EQ(free_space(stars, Polygon{}).polygons()[0].holes.size(), 25u);
  // A robot bigger than the workspace has no free space.
  const Polygon huge = make_rectangle(Decimal(0), Decimal(0), Decimal(20), Decimal(1));
  EXPECT_TRUE(free_space(s, huge).empty());
}

}  // namespace
}  // namespace cspace
