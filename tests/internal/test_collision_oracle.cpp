// SPDX-License-Identifier: MIT
// FCL's verdicts against exact geometry: on random poses, CollisionWorld::collides equals the
// exact answer (the robot placed in doubles, those doubles read exactly, related to every
// obstacle and the bounds with CGAL), and clearance the exact distance, for every pose not
// within 1e-9 of contact. Rigid robots (a box, a non-convex polygon) and 10-link chains (line
// segments in OMPL's horn channel; wide links among the write-up's obstacles, self-collision
// included).
#include <cspace/collision.hpp>
#include <cspace/region.hpp>
#include <cspace/scene_io.hpp>

#include "detail/cgal.hpp"
#include "trials.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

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

// Why the world measures distances itself: FCL 0.7's default solver (libccd) gets the distance
// of two unit boxes 4 apart along y wrong (FCL issue 508: 3.16); the independent GJK solver
// gets this case right (though not every pose: see ring_distance in the world), and the world,
// which measures in the plane, too.
TEST(CollisionOracle, FclIssue508) {
  auto box = std::make_shared<fcl::Box<double>>(1, 1, 1);
  fcl::Transform3<double> there = fcl::Transform3<double>::Identity();
  there.translation() = fcl::Vector3<double>(0, 4, 0);
  const fcl::CollisionObject<double> a(box), b(box, there);
  auto solve = [&](fcl::GJKSolverType type) {
    fcl::DistanceRequest<double> request;
    request.gjk_solver_type = type;
    fcl::DistanceResult<double> result;
    fcl::distance(&a, &b, request, result);
    return result.min_distance;
  };
  const double libccd = solve(fcl::GST_LIBCCD), indep = solve(fcl::GST_INDEP);
  std::printf("two unit boxes 4 apart along y: libccd %.17g, independent GJK %.17g, exact 3\n", libccd, indep);
  EXPECT_GT(std::fabs(libccd - 3.0), 1e-3);
  EXPECT_NEAR(indep, 3.0, 1e-9);
  const CollisionWorld world(parse_scene("rect A -0.5 -0.5 1 1\n"));
  EXPECT_NEAR(world.clearance(CollisionRobot::box(1, 1), Pose2{{0, 4}, 0}).distance, 3.0, 1e-12);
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

// --- chains ------------------------------------------------------------------------------

double distance(const detail::CSegment& a, const detail::CSegment& b) {
  return std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b)));
}
double distance(const detail::CPoint& p, const detail::CSegment& s) {
  return std::sqrt(CGAL::to_double(CGAL::squared_distance(p, s)));
}

// An obstacle's exact boundary, converted once.
struct ExactObstacle {
  std::vector<detail::CSegment> edges;
  detail::CPolygonWithHoles shape;
  Point2 lo, hi;  // its box in doubles, for skipping far obstacles only
};

std::vector<ExactObstacle> exact_obstacles(const Scene& scene) {
  std::vector<ExactObstacle> out;
  for (const Obstacle& o : scene.obstacles) {
    ExactObstacle e{segments_of(o.shape.outer), detail::to_cgal(o.shape), {}, {}};
    for (const Polygon& h : o.shape.holes) {
      const auto more = segments_of(h);
      e.edges.insert(e.edges.end(), more.begin(), more.end());
    }
    const ExactBox2 b = bounding_box(o.shape.outer);
    e.lo = b.min.approx();
    e.hi = b.max.approx();
    out.push_back(std::move(e));
  }
  return out;
}

// A link's outline placed in doubles, read exactly: two ends for a segment, four corners for a
// wide link (counter-clockwise).
struct ExactLink {
  std::vector<Point2> points;
  std::vector<detail::CSegment> edges;
  detail::CPolygon polygon;  // wide links only
  Point2 lo, hi;
};

ExactLink exact_link(const std::vector<Point2>& points) {
  ExactLink l;
  l.points = points;
  std::vector<detail::CPoint> exact;
  for (const Point2& p : points) exact.push_back(detail::to_cgal(ExactPoint2{Decimal::from_double(p.x()), Decimal::from_double(p.y())}));
  const std::size_t edges = points.size() == 2 ? 1 : points.size();
  for (std::size_t i = 0; i < edges; ++i) l.edges.emplace_back(exact[i], exact[(i + 1) % exact.size()]);
  if (points.size() > 2) l.polygon = detail::CPolygon(exact.begin(), exact.end());
  l.lo = l.hi = points[0];
  for (const Point2& p : points) {
    l.lo = l.lo.cwiseMin(p);
    l.hi = l.hi.cwiseMax(p);
  }
  return l;
}

double box_gap(const Point2& alo, const Point2& ahi, const Point2& blo, const Point2& bhi) {
  return std::max({blo.x() - ahi.x(), alo.x() - bhi.x(), blo.y() - ahi.y(), alo.y() - bhi.y(), 0.0});
}

// Two closed shapes given by their edges, exactly: they meet when two edges meet or one lies
// inside the other (`inside`); the verdict is near (not compared) when an end of an edge lies
// within kNear of an edge of the other, since only then can a move of kNear make or undo a
// contact. `apart` gets their distance when they do not meet.
void relate_edges(const std::vector<detail::CSegment>& a, const std::vector<detail::CSegment>& b, bool inside, Exact& e,
                  double& apart) {
  bool meets = inside;
  double ends = HUGE_VAL;
  double least = HUGE_VAL;
  for (const auto& p : a) {
    for (const auto& q : b) {
      if (CGAL::do_intersect(p, q)) meets = true;
      ends = std::min({ends, distance(p.source(), q), distance(p.target(), q), distance(q.source(), p), distance(q.target(), p)});
      least = std::min(least, distance(p, q));
    }
  }
  if (ends <= kNear) e.near = true;
  if (meets) {
    e.colliding = true;
    return;
  }
  apart = std::min(apart, least);
}

// A link against one obstacle. Obstacles whose box lies farther than the nearest distance so
// far (plus a margin far above rounding) are skipped: they can neither meet the link nor be
// nearest.
void link_against(const ExactLink& l, const ExactObstacle& o, Exact& e, double& nearest) {
  if (box_gap(l.lo, l.hi, o.lo, o.hi) > nearest + 1e-6) return;
  const bool inside = detail::bounded_side(o.shape, l.edges[0].source()) == CGAL::ON_BOUNDED_SIDE ||
                      (l.points.size() > 2 && l.polygon.bounded_side(o.edges[0].source()) == CGAL::ON_BOUNDED_SIDE);
  relate_edges(l.edges, o.edges, inside, e, nearest);
}

void point_in_bounds(const Scene& scene, const Point2& p, Exact& e, double& nearest) {
  if (!scene.bounds) return;
  const Point2 lo = scene.bounds->min.approx(), hi = scene.bounds->max.approx();
  const double inside = std::min({p.x() - lo.x(), hi.x() - p.x(), p.y() - lo.y(), hi.y() - p.y()});
  if (inside <= 0) e.colliding = true;
  if (std::fabs(inside) <= kNear) e.near = true;
  nearest = std::min(nearest, inside);
}

// The chain placed in doubles the plain way (each link from the previous one's end along the
// summed heading): segments for width-0 links, rectangles otherwise.
std::vector<ExactLink> place(const std::vector<ChainLink>& links, const ChainPose& pose) {
  std::vector<ExactLink> out;
  Point2 at = pose.base.position;
  double heading = pose.base.theta;
  for (std::size_t i = 0; i < links.size(); ++i) {
    heading += pose.joints[i];
    const Point2 d(std::cos(heading), std::sin(heading));
    const Point2 end = at + d * links[i].length;
    if (links[i].width > 0) {
      const Point2 n = Point2(-d.y(), d.x()) * (links[i].width / 2);
      out.push_back(exact_link({at - n, end - n, end + n, at + n}));
    } else {
      out.push_back(exact_link({at, end}));
    }
    at = end;
  }
  return out;
}

Exact exact_chain_answer(const Scene& scene, const std::vector<ExactObstacle>& obstacles, const std::vector<ExactLink>& links) {
  Exact e;
  double nearest = HUGE_VAL;
  for (const ExactLink& l : links) {
    for (const ExactObstacle& o : obstacles) link_against(l, o, e, nearest);
    for (const Point2& p : l.points) point_in_bounds(scene, p, e, nearest);
  }
  // Links that do not share a joint (their distance is not part of the clearance).
  for (std::size_t i = 0; i < links.size(); ++i) {
    for (std::size_t j = i + 2; j < links.size(); ++j) {
      const ExactLink &a = links[i], &b = links[j];
      if (box_gap(a.lo, a.hi, b.lo, b.hi) > 1e-6) continue;
      const bool inside = (a.points.size() > 2 && a.polygon.bounded_side(b.edges[0].source()) == CGAL::ON_BOUNDED_SIDE) ||
                          (b.points.size() > 2 && b.polygon.bounded_side(a.edges[0].source()) == CGAL::ON_BOUNDED_SIDE);
      double self = HUGE_VAL;
      relate_edges(a.edges, b.edges, inside, e, self);
      if (self <= kNear) e.near = true;
    }
  }
  e.distance = nearest;
  if (!e.colliding && nearest <= kNear) e.near = true;
  return e;
}

// Random joint angles within `spread` of `middle` on a base drawn by `base`.
template <class Base>
void compare_chain(const char* kind, const Scene& scene, const std::vector<ChainLink>& links, const std::vector<double>& middle,
                   double spread, Base base, int poses, std::uint64_t seed) {
  const CollisionWorld world(scene);
  const std::vector<ExactObstacle> obstacles = exact_obstacles(scene);
  const CollisionRobot robot = CollisionRobot::chain(links);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> joint(-spread, spread);
  int compared = 0, near = 0, colliding = 0, free = 0, self = 0;
  for (int i = 0; i < poses; ++i) {
    ChainPose pose{base(rng), std::vector<double>(links.size())};
    for (std::size_t k = 0; k < links.size(); ++k) pose.joints[k] = middle[k] + joint(rng);
    const Exact e = exact_chain_answer(scene, obstacles, place(links, pose));
    if (e.near) {
      ++near;
      continue;
    }
    ++compared;
    const CollisionHit hit = world.collides(robot, pose);
    ASSERT_EQ(hit.colliding, e.colliding) << kind << " pose " << i << " (" << hit.what << ")";
    if (e.colliding) {
      ++colliding;
      self += hit.what.rfind("links ", 0) == 0;
      continue;
    }
    ++free;
    const double c = world.clearance(robot, pose).distance;
    ASSERT_NEAR(c, e.distance, 1e-9 * std::max(1.0, e.distance)) << kind << " pose " << i;
  }
  std::printf("%s: %d poses compared (%d colliding, %d of them with itself; %d free), %d within 1e-9 of contact\n", kind,
              compared, colliding, self, free, near);
  EXPECT_GT(colliding, poses / 10);
  EXPECT_GT(free, poses / 10);
}

TEST(CollisionOracle, SegmentChainInTheHornAgreesWithExactGeometry) {
  const Scene s = read_scene_file(std::string(CSPACE_DATA_DIR) + "/chain-horn-10.scene");
  ASSERT_TRUE(s.chain.has_value());
  std::vector<ChainLink> links;
  for (const Decimal& l : s.chain->lengths) links.push_back({l.to_double(), 0.0});
  // The base stays at the channel's mouth (as in OMPL's demo); the joints within 20° of the
  // start, curled inside the channel.
  std::vector<double> start;
  for (const Decimal& d : s.chain->start_degrees) start.push_back(d.to_double() * M_PI / 180);
  compare_chain("10-link chain in the horn", s, links, start, 20 * M_PI / 180, [](std::mt19937_64&) { return Pose2{{0, 0}, 0}; },
                test::trials(10000), 13);
}

TEST(CollisionOracle, WideChainAgreesWithExactGeometry) {
  const std::vector<ChainLink> links(10, ChainLink{0.3, 0.05});
  std::uniform_real_distribution<double> x(0.5, 9.5), turn(-M_PI, M_PI);
  compare_chain("10-link chain of 0.05-wide links", oracle_scene(), links, std::vector<double>(10, 0.0), 100 * M_PI / 180,
                [&](std::mt19937_64& rng) { return Pose2{{x(rng), x(rng)}, turn(rng)}; }, test::trials(10000), 17);
}

}  // namespace
}  // namespace cspace
