// SPDX-License-Identifier: MIT
// FCL's verdicts against exact geometry: on random poses, CollisionWorld::collides equals the
// exact answer (the robot placed in doubles, those doubles read exactly, related to every
// obstacle and the bounds with CGAL), and clearance the exact distance, for every pose not
// within 1e-9 of contact.
#include <cspace/collision.hpp>
#include <cspace/region.hpp>
#include <cspace/scene_io.hpp>

#include "detail/cgal.hpp"
#include "trials.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <random>

namespace cspace {
namespace {

constexpr double kNear = 1e-9;

struct Exact {
  bool colliding = false;
  bool near = false;        // within kNear of contact: not compared
  double distance = 0.0;    // exact distance to the nearest obstacle or wall, when free
};

std::vector<detail::CSegment> segments_of(const Polygon& p) {
  std::vector<detail::CSegment> out;
  for (std::size_t i = 0; i < p.vertices.size(); ++i) {
    out.emplace_back(detail::to_cgal(p.vertices[i]), detail::to_cgal(p.vertices[(i + 1) % p.vertices.size()]));
  }
  return out;
}

double perimeter(const Region& r) {
  double sum = 0;
  for (const ApproxPolygon& p : r.polygons()) {
    auto ring = [&](const std::vector<Point2>& v) {
      for (std::size_t i = 0; i < v.size(); ++i) sum += (v[(i + 1) % v.size()] - v[i]).norm();
    };
    ring(p.outer);
    for (const auto& h : p.holes) ring(h);
  }
  return sum;
}

// The robot's outline at `pose`, placed in doubles (as FCL places it), read exactly.
Polygon placed(const std::vector<Point2>& body, const Pose2& pose) {
  const Eigen::Rotation2Dd turn(pose.theta);
  Polygon out;
  for (const Point2& v : body) {
    const Point2 p = turn * v + pose.position;
    out.vertices.push_back({Decimal::from_double(p.x()), Decimal::from_double(p.y())});
  }
  return out;
}

Exact exact_answer(const Scene& scene, const Polygon& robot) {
  Exact e;
  double nearest = HUGE_VAL;
  const Region r{robot};
  const std::vector<detail::CSegment> robot_edges = segments_of(robot);
  const ExactBox2 rb = bounding_box(robot);
  for (const Obstacle& o : scene.obstacles) {
    // Boxes apart by more than kNear (exactly): the shapes are apart too; only the distance is
    // needed then.
    const ExactBox2 ob = bounding_box(o.shape.outer);
    const Decimal gap = Decimal::parse("0.000000001");
    const bool apart = rb.max.x + gap < ob.min.x || ob.max.x + gap < rb.min.x || rb.max.y + gap < ob.min.y ||
                       ob.max.y + gap < rb.min.y;
    const Region q = apart ? Region() : Region{o.shape};
    const Relation rel = apart ? Relation{} : relate(r, q);
    if (rel.contact == Contact::overlapping) {
      e.colliding = true;
      // To separate them takes a move of at least area / perimeter of their intersection.
      const Region common = r.intersected(q);
      if (common.area() / perimeter(common) <= kNear) e.near = true;
      continue;
    }
    if (rel.contact == Contact::touching) {
      e.colliding = true;
      e.near = true;
      continue;
    }
    std::vector<detail::CSegment> edges = segments_of(o.shape.outer);
    for (const Polygon& h : o.shape.holes) {
      const auto more = segments_of(h);
      edges.insert(edges.end(), more.begin(), more.end());
    }
    for (const auto& a : robot_edges) {
      for (const auto& b : edges) nearest = std::min(nearest, std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b))));
    }
  }
  if (scene.bounds) {
    const Point2 lo = scene.bounds->min.approx(), hi = scene.bounds->max.approx();
    for (const ExactPoint2& v : robot.vertices) {
      // Bounds are exact here (integers); the vertex is the double FCL used.
      const Point2 p = v.approx();
      const double inside = std::min({p.x() - lo.x(), hi.x() - p.x(), p.y() - lo.y(), hi.y() - p.y()});
      if (inside <= 0) e.colliding = true;
      if (std::fabs(inside) <= kNear) e.near = true;
      nearest = std::min(nearest, inside);
    }
  }
  e.distance = nearest;
  if (!e.colliding && nearest <= kNear) e.near = true;
  return e;
}

void compare(const char* kind, const Scene& scene, const CollisionRobot& robot, const std::vector<Point2>& body,
             int poses, std::uint64_t seed) {
  const CollisionWorld world(scene);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(-0.5, 10.5), y(-0.5, 10.5), turn(-M_PI, M_PI);
  int compared = 0, near = 0, colliding = 0, free = 0;
  for (int i = 0; i < poses; ++i) {
    const Pose2 pose{{x(rng), y(rng)}, turn(rng)};
    const Exact e = exact_answer(scene, placed(body, pose));
    if (e.near) {
      ++near;
      continue;
    }
    ++compared;
    const CollisionHit hit = world.collides(robot, pose);
    ASSERT_EQ(hit.colliding, e.colliding) << kind << " pose " << i << ": " << pose.position.transpose() << " " << pose.theta;
    if (e.colliding) {
      ++colliding;
      continue;
    }
    ++free;
    const double c = world.clearance(robot, pose).distance;
    ASSERT_NEAR(c, e.distance, 1e-9 * std::max(1.0, e.distance)) << kind << " pose " << i;
  }
  std::printf("%s: %d poses compared (%d colliding, %d free), %d within 1e-9 of contact\n", kind, compared, colliding,
              free, near);
  EXPECT_GT(colliding, poses / 10);
  EXPECT_GT(free, poses / 10);
}

// env2 of the write-up plus a non-convex obstacle and one with a hole.
Scene oracle_scene() {
  return parse_scene(
      "bounds 0 0 10 10\n"
      "rect A 2 2 1 3\nrect B 5 5 3 3\nrect C 8 0 1 4\n"
      "obstacle U 0.5 6 2.5 6 2.5 9 2 9 2 6.5 1 6.5 1 9 0.5 9\n"
      "rect H 4 0.5 3 3\nhole H 4.5 1 6.5 1 6.5 3 4.5 3\n");
}

TEST(CollisionOracle, BoxRobotAgreesWithExactGeometry) {
  const std::vector<Point2> body{{-0.5, -0.25}, {0.5, -0.25}, {0.5, 0.25}, {-0.5, 0.25}};
  compare("box", oracle_scene(), CollisionRobot::box(1, 0.5), body, test::trials(10000), 7);
}

TEST(CollisionOracle, NonConvexRobotAgreesWithExactGeometry) {
  const Scene r = parse_scene("robot L 0 0 0.8 0 0.8 0.2 0.2 0.2 0.2 0.6 0 0.6\n");
  std::vector<Point2> body;
  for (const ExactPoint2& v : r.robot->shape.vertices) body.push_back(v.approx());
  compare("L-shaped", oracle_scene(), CollisionRobot::rigid(*r.robot), body, test::trials(10000), 11);
}

}  // namespace
}  // namespace cspace
