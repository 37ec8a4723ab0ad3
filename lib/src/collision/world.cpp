// SPDX-License-Identifier: MIT
// CollisionWorld and CollisionRobot: scenes and robots as FCL geometry. The exact polygons are
// split into convex pieces with CGAL, in exact arithmetic, then handed to FCL in doubles.
#include <cspace/collision.hpp>
#include <cspace/error.hpp>
#include <cspace/region.hpp>

#include "detail/cgal.hpp"
#include "detail/region_impl.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Partition_traits_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/partition_2.h>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <list>
#include <utility>

namespace cspace {
namespace {

using detail::CPoint;
using detail::CPolygon;
using detail::CPolygonWithHoles;
using detail::Kernel;

using Geometry = fcl::CollisionGeometry<double>;
using Object = fcl::CollisionObject<double>;

// What an FCL object of the world stands for (its user data).
struct Tag {
  std::optional<std::size_t> obstacle;
  std::string what;
};

// Convex pieces of a polygon with holes, each counter-clockwise: CGAL's approximate convex
// partition (Hertel–Mehlhorn: at most four times the optimum) for a polygon without holes, and
// the triangles of its constrained Delaunay triangulation inside the polygon otherwise.
std::vector<CPolygon> convex_pieces(const CPolygonWithHoles& polygon) {
  std::vector<CPolygon> out;
  if (!polygon.has_holes()) {
    CPolygon outer = detail::counterclockwise(polygon.outer_boundary());
    if (outer.is_convex()) return {outer};
    using Traits = CGAL::Partition_traits_2<Kernel>;
    std::list<Traits::Polygon_2> parts;
    CGAL::approx_convex_partition_2(outer.vertices_begin(), outer.vertices_end(), std::back_inserter(parts));
    for (const auto& p : parts) out.emplace_back(p.vertices_begin(), p.vertices_end());
    return out;
  }
  // Faces inside the polygon lie an odd number of constraints away from the infinite face:
  // flood each nesting level from the faces just across the previous level's constraints.
  struct FaceInfo {
    int depth = -1;
  };
  using Vb = CGAL::Triangulation_vertex_base_2<Kernel>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel, CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
  Cdt cdt;
  auto insert_ring = [&](const CPolygon& ring) {
    for (auto e = ring.edges_begin(); e != ring.edges_end(); ++e) cdt.insert_constraint(e->source(), e->target());
  };
  insert_ring(polygon.outer_boundary());
  for (auto h = polygon.holes_begin(); h != polygon.holes_end(); ++h) insert_ring(*h);
  std::vector<Cdt::Edge> border;
  auto flood = [&](Cdt::Face_handle start, int depth) {
    if (start->info().depth != -1) return;
    std::vector<Cdt::Face_handle> stack{start};
    start->info().depth = depth;
    while (!stack.empty()) {
      const Cdt::Face_handle f = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        const Cdt::Face_handle n = f->neighbor(i);
        if (n->info().depth != -1) continue;
        if (cdt.is_constrained(Cdt::Edge(f, i))) {
          border.emplace_back(f, i);
        } else {
          n->info().depth = depth;
          stack.push_back(n);
        }
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while (!border.empty()) {
    const Cdt::Edge e = border.back();
    border.pop_back();
    const Cdt::Face_handle n = e.first->neighbor(e.second);
    if (n->info().depth == -1) flood(n, e.first->info().depth + 1);
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().depth % 2 == 1) {
      CPolygon t;
      for (int i = 0; i < 3; ++i) t.push_back(f->vertex(i)->point());
      out.push_back(detail::counterclockwise(t));
    }
  }
  return out;
}

// An FCL convex prism over a convex polygon (doubles), from z = -half_height to +half_height.
std::shared_ptr<Geometry> prism(const std::vector<Point2>& ring, double half_height) {
  const int n = static_cast<int>(ring.size());
  auto vertices = std::make_shared<std::vector<fcl::Vector3<double>>>();
  for (const Point2& p : ring) vertices->emplace_back(p.x(), p.y(), -half_height);
  for (const Point2& p : ring) vertices->emplace_back(p.x(), p.y(), half_height);
  // Faces as FCL reads them: a vertex count, then that many indices, counter-clockwise seen
  // from outside.
  auto faces = std::make_shared<std::vector<int>>();
  faces->push_back(n);  // bottom, seen from below: clockwise in the plane
  for (int i = n - 1; i >= 0; --i) faces->push_back(i);
  faces->push_back(n);  // top
  for (int i = 0; i < n; ++i) faces->push_back(n + i);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    faces->insert(faces->end(), {4, i, j, n + j, n + i});
  }
  return std::make_shared<fcl::Convex<double>>(vertices, n + 2, faces);
}

std::vector<Point2> doubles(const CPolygon& p) {
  std::vector<Point2> out;
  for (const CPoint& v : p.container()) out.push_back(detail::to_point2(v));
  return out;
}

bool is_axis_rectangle(const Polygon& p) {
  if (p.vertices.size() != 4) return false;
  for (std::size_t i = 0; i < 4; ++i) {
    const ExactPoint2& a = p.vertices[i];
    const ExactPoint2& b = p.vertices[(i + 1) % 4];
    if (!(a.x == b.x) && !(a.y == b.y)) return false;
  }
  return true;
}

// The turn by `theta` as the matrix every placement uses: the walls' vertex checks, the tight
// boxes below and FCL's transforms see the same rotated points.
Eigen::Matrix2d turn_matrix(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

fcl::Transform3<double> transform_of(const Eigen::Matrix2d& turn, const Point2& at) {
  fcl::Transform3<double> t = fcl::Transform3<double>::Identity();
  t.linear().topLeftCorner<2, 2>() = turn;
  t.translation() = fcl::Vector3<double>(at.x(), at.y(), 0);
  return t;
}

// A robot part placed for one query, with its tight bounding box. FCL bounds a turned object
// by a cube as wide as its local box's circumscribed sphere, which for a prism far taller than
// the scene covers the whole scene, so the broadphase would hand every obstacle to the
// narrowphase. Here the box is the part's placed vertices in the plane (padded by a few
// rounding errors) and its height in z. Built from a null geometry first, so that the shared
// robot geometry is never written (FCL's constructors recompute its local box: a data race
// between threads).
class Part : public Object {
 public:
  // `ring`: the part's vertices in the world, counter-clockwise (two for a segment).
  Part(const std::shared_ptr<Geometry>& geometry, const fcl::Transform3<double>& where, std::vector<Point2> ring,
       double half_height)
      : Object(std::shared_ptr<Geometry>()), ring_(std::move(ring)) {
    cgeom = geometry;
    cgeom_const = geometry;
    t = where;
    user_data = nullptr;
    Point2 lo = ring_.front(), hi = lo;
    for (const Point2& p : ring_) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const double pad = 1e-12 * std::max({1.0, lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff()});
    aabb.min_ = fcl::Vector3<double>(lo.x() - pad, lo.y() - pad, -half_height);
    aabb.max_ = fcl::Vector3<double>(hi.x() + pad, hi.y() + pad, half_height);
  }
  const std::vector<Point2>& ring() const { return ring_; }

 private:
  std::vector<Point2> ring_;
};

double point_segment_squared(const Point2& p, const Point2& a, const Point2& b) {
  const Point2 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + ab * t - p).squaredNorm();
}

double cross(const Point2& a, const Point2& b) { return a.x() * b.y() - a.y() * b.x(); }

// The distance between two convex polygons (or segments: two vertices) in the plane that do
// not overlap, from their vertices in doubles: between disjoint convex sets it is attained
// from a vertex of one to an edge of the other. Two edges that cross give 0.
//
// Why not FCL's GJK: on prisms and boxes FCL 0.7's independent GJK stops early on some poses
// (when a support point repeats) and returns more than the distance, by up to 5 % in the
// oracle test (0.6876 for 0.6521), and an overestimate would let a certified motion step into
// an obstacle. The libccd solver is worse (FCL issue 508).
double ring_distance(const std::vector<Point2>& a, const std::vector<Point2>& b) {
  double least = std::numeric_limits<double>::infinity();  // squared
  const std::size_t na = a.size() == 2 ? 1 : a.size(), nb = b.size() == 2 ? 1 : b.size();
  for (std::size_t i = 0; i < na; ++i) {
    const Point2 &p = a[i], &q = a[(i + 1) % a.size()];
    for (std::size_t j = 0; j < nb; ++j) {
      const Point2 &r = b[j], &s = b[(j + 1) % b.size()];
      const double o1 = cross(q - p, r - p), o2 = cross(q - p, s - p), o3 = cross(s - r, p - r), o4 = cross(s - r, q - r);
      if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return 0.0;
      least = std::min({least, point_segment_squared(p, r, s), point_segment_squared(q, r, s), point_segment_squared(r, p, q),
                        point_segment_squared(s, p, q)});
    }
  }
  return std::sqrt(least);
}

// A chain's links placed for one pose: each link's part and its four corners in the plane.
struct PlacedChain {
  std::vector<Part> links;  // each with its outline: two ends for a segment, four corners otherwise
};

}  // namespace

// --- robots ------------------------------------------------------------------------------

struct CollisionRobot::Impl {
  bool chain = false;
  std::vector<ChainLink> links;
  std::string name;
  std::vector<std::vector<Point2>> rings;  // the convex pieces, body frame
  std::vector<std::shared_ptr<Geometry>> pieces;
  double radius = 0;
  double half_height = 1;  // of every piece
};

namespace {

constexpr double kRobotHalfHeight = 1.0;  // scaled with the robot below

std::shared_ptr<const CollisionRobot::Impl> robot_from(const std::string& name, const std::vector<std::vector<Point2>>& rings) {
  auto impl = std::make_shared<CollisionRobot::Impl>();
  impl->name = name;
  impl->rings = rings;
  for (const auto& r : rings) {
    for (const Point2& p : r) impl->radius = std::max(impl->radius, p.norm());
  }
  // The robot's prisms reach half as far in z as the obstacles' (both far beyond any in-plane
  // size), so every contact FCL finds is a contact in the plane.
  impl->half_height = std::max(kRobotHalfHeight, 1e3 * impl->radius);
  for (const auto& r : rings) {
    impl->pieces.push_back(prism(r, impl->half_height));
    impl->pieces.back()->computeLocalAABB();  // once, here: placements never write it
  }
  return impl;
}

}  // namespace

CollisionRobot CollisionRobot::rigid(const Robot& robot) {
  // (A chain is made by chain(); rigid robots keep their outline's convex pieces.)
  if (robot.is_point()) throw InvalidArgument("a collision robot needs an outline; '" + robot.name + "' is a point");
  validate(PolygonWithHoles{robot.shape, {}}, robot.name);
  std::vector<std::vector<Point2>> rings;
  for (const CPolygon& piece : convex_pieces(CPolygonWithHoles(detail::to_cgal(robot.shape)))) rings.push_back(doubles(piece));
  return CollisionRobot(robot_from(robot.name, rings));
}

CollisionRobot CollisionRobot::box(double width, double height) {
  if (!(std::isfinite(width) && std::isfinite(height) && width > 0 && height > 0)) {
    throw InvalidArgument("a box robot needs a finite positive width and height");
  }
  const double w = width / 2, h = height / 2;
  return CollisionRobot(robot_from("rect", {{{-w, -h}, {w, -h}, {w, h}, {-w, h}}}));
}

CollisionRobot CollisionRobot::chain(const std::vector<ChainLink>& links) {
  if (links.empty()) throw InvalidArgument("a chain needs at least one link");
  auto impl = std::make_shared<Impl>();
  impl->chain = true;
  impl->links = links;
  impl->name = "chain";
  double reach = 0;
  for (std::size_t i = 0; i < links.size(); ++i) {
    const ChainLink& l = links[i];
    if (!(std::isfinite(l.length) && l.length > 0)) {
      throw InvalidArgument("chain link " + std::to_string(i + 1) + ": the length must be finite and positive");
    }
    if (!(std::isfinite(l.width) && l.width >= 0)) {
      throw InvalidArgument("chain link " + std::to_string(i + 1) + ": the width must be finite and not negative");
    }
    reach += l.length + l.width;
  }
  if (!std::isfinite(reach)) throw InvalidArgument("the chain's total length must be finite");
  impl->radius = reach;
  impl->half_height = std::max(kRobotHalfHeight, 1e3 * reach);
  // A link is a box along its x axis, centred on the link's middle (width 0: a flat box, which
  // FCL's GJK treats as the segment it is).
  for (const ChainLink& l : links) {
    impl->pieces.push_back(std::make_shared<fcl::Box<double>>(l.length, l.width, 2 * impl->half_height));
    impl->pieces.back()->computeLocalAABB();
  }
  return CollisionRobot(std::move(impl));
}

bool CollisionRobot::is_chain() const { return impl_->chain; }
const std::vector<ChainLink>& CollisionRobot::links() const { return impl_->links; }

const std::string& CollisionRobot::name() const { return impl_->name; }
std::size_t CollisionRobot::pieces() const { return impl_->pieces.size(); }
double CollisionRobot::radius() const { return impl_->radius; }

// --- the world ---------------------------------------------------------------------------

struct CollisionWorld::Impl {
  std::vector<std::unique_ptr<Object>> objects;
  std::vector<Tag> tags;  // by object
  std::vector<std::vector<Point2>> rings;  // by object: its outline in the plane, for distances
  fcl::DynamicAABBTreeCollisionManager<double> manager;
  double half_height = 1.0;
  std::optional<Box2> bounds;     // a robot point outside or on it hits "bounds"
  std::optional<Box2> enclosed;   // the box the enclosure walls fill: beyond it hits "enclosure"

  void add(std::shared_ptr<Geometry> geometry, const fcl::Transform3<double>& where, Tag tag, std::vector<Point2> ring) {
    auto object = std::make_unique<Object>(std::move(geometry), where);
    tags.push_back(std::move(tag));
    rings.push_back(std::move(ring));
    objects.push_back(std::move(object));
  }
  void add_piece(const std::vector<Point2>& ring, const Tag& tag) {
    add(prism(ring, half_height), fcl::Transform3<double>::Identity(), tag, ring);
  }
  // An axis-parallel box from lo to hi, as an FCL box.
  void add_box(const Point2& lo, const Point2& hi, const Tag& tag) {
    fcl::Transform3<double> where = fcl::Transform3<double>::Identity();
    where.translation() = fcl::Vector3<double>((lo.x() + hi.x()) / 2, (lo.y() + hi.y()) / 2, 0);
    add(std::make_shared<fcl::Box<double>>(hi.x() - lo.x(), hi.y() - lo.y(), 2 * half_height), where, tag,
        {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}});
  }

  // Objects store their index in the tag table as user data (set once all are added, since the
  // vectors may move while growing).
  void finish() {
    std::vector<Object*> raw;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      objects[i]->setUserData(reinterpret_cast<void*>(i + 1));
      objects[i]->computeAABB();
      raw.push_back(objects[i].get());
    }
    // FCL's default top-down build splits each node along its box's longest side, which for
    // prisms far taller than the scene is z, where every centre is 0: the tree degenerates into
    // a list (a check then grows linearly with the obstacles). The other top-down rule splits
    // along the axis whose centres divide most evenly, which is never z here.
    manager.tree_topdown_level = 1;
    manager.registerObjects(raw);
    manager.setup();
  }
  const Tag& tag_of(const Object* o) const {
    return tags[reinterpret_cast<std::size_t>(o->getUserData()) - 1];
  }

  // What every query asks of one placed robot part (a convex piece, a chain link), shared by
  // rigid robots and chains:
  // a wall hit by the robot point p (outside or on the bounds, beyond the enclosures' walls),
  // which the walls themselves may be too thin to report;
  std::optional<CollisionHit> wall_hit(const Point2& p) const;
  // the obstacle or wall the part overlaps or touches, if any;
  std::optional<CollisionHit> obstacle_hit(Object& part) const;
  // `out` lowered to the part's distance to the nearest obstacle or wall, when nearer.
  void lower_to_nearest(Part& part, Clearance& out) const;
  // A rigid robot's placed pieces against the walls (every vertex first: the walls may be too
  // thin for FCL to report) and the obstacles.
  CollisionHit pieces_hit(std::vector<Part>& parts) const;
  // A chain's placed links against the walls, the obstacles and each other; its clearance.
  CollisionHit chain_hit(PlacedChain& chain) const;
  Clearance chain_clearance(PlacedChain& chain) const;
};

CollisionWorld::CollisionWorld(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  validate(scene);
  // Far beyond any in-plane size: the scene's extent (coordinates are at most 1e100 in size).
  const Box2 e = extent(scene);
  const double size = std::max({1.0, (e.max - e.min).maxCoeff(), e.min.cwiseAbs().maxCoeff(), e.max.cwiseAbs().maxCoeff()});
  impl_->half_height = 1e4 * size;
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    const Obstacle& o = scene.obstacles[i];
    const Tag tag{i, o.name};
    if (o.shape.holes.empty() && is_axis_rectangle(o.shape.outer)) {
      const ExactBox2 b = bounding_box(o.shape.outer);
      impl_->add_box(b.min.approx(), b.max.approx(), tag);
      continue;
    }
    for (const CPolygon& piece : convex_pieces(detail::to_cgal(o.shape))) impl_->add_piece(doubles(piece), tag);
  }
  // Walls: a frame around the bounds, and what lies outside the enclosures within a box around
  // everything, as convex pieces.
  const double margin = size;
  if (scene.bounds) {
    const Point2 lo = scene.bounds->min.approx(), hi = scene.bounds->max.approx();
    impl_->bounds = Box2{lo, hi};
    const Tag wall{std::nullopt, "bounds"};
    impl_->add_box({lo.x() - margin, lo.y() - margin}, {lo.x(), hi.y() + margin}, wall);  // left
    impl_->add_box({hi.x(), lo.y() - margin}, {hi.x() + margin, hi.y() + margin}, wall);  // right
    impl_->add_box({lo.x(), lo.y() - margin}, {hi.x(), lo.y()}, wall);                    // below
    impl_->add_box({lo.x(), hi.y()}, {hi.x(), hi.y() + margin}, wall);                    // above
  }
  if (!scene.enclosures.empty()) {
    std::vector<Region> inside;
    for (const Polygon& p : scene.enclosures) inside.emplace_back(p);
    const ExactBox2 big{{Decimal::from_double(std::floor(e.min.x() - margin)), Decimal::from_double(std::floor(e.min.y() - margin))},
                        {Decimal::from_double(std::ceil(e.max.x() + margin)), Decimal::from_double(std::ceil(e.max.y() + margin))}};
    const Region outside = Region::box(big).subtracted(Region::union_of(inside));
    impl_->enclosed = Box2{big.min.approx(), big.max.approx()};
    for (const CPolygonWithHoles& p : outside.impl().polygons) {
      for (const CPolygon& piece : convex_pieces(p)) impl_->add_piece(doubles(piece), Tag{std::nullopt, "enclosure"});
    }
  }
  impl_->finish();
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

std::size_t CollisionWorld::objects() const { return impl_->objects.size(); }

namespace {


struct CollideData {
  fcl::CollisionRequest<double> request;
  const Object* hit = nullptr;
  const Object* robot_piece = nullptr;
};

bool collide_callback(Object* a, Object* b, void* data) {
  auto* d = static_cast<CollideData*>(data);
  fcl::CollisionResult<double> result;
  fcl::collide(a, b, d->request, result);
  if (result.isCollision()) {
    d->hit = a == d->robot_piece ? b : a;
    return true;  // stop: one contact answers the query
  }
  return false;
}

// The nearest obstacle piece to one robot part: FCL's broadphase offers the pieces by the
// distance of their boxes, the distance itself is measured in the plane (ring_distance).
struct DistanceData {
  const std::vector<std::vector<Point2>>* rings = nullptr;
  const Part* part = nullptr;
  double best = std::numeric_limits<double>::infinity();
  const Object* nearest = nullptr;
};

bool distance_callback(Object* a, Object* b, void* data, double& dist) {
  auto* d = static_cast<DistanceData*>(data);
  const Object* other = a == d->part ? b : a;
  const std::size_t index = reinterpret_cast<std::size_t>(other->getUserData()) - 1;
  const double r = ring_distance(d->part->ring(), (*d->rings)[index]);
  if (r < d->best) {
    d->best = r;
    d->nearest = other;
  }
  dist = d->best;
  return d->best <= 0;  // touching or overlapping: nothing is nearer
}

}  // namespace

namespace {

void require_rigid(const CollisionRobot& robot) {
  if (robot.is_chain()) throw InvalidArgument("a chain is placed by a ChainPose (base and joint angles), not a Pose2");
}

void require_finite(const Pose2& pose) {
  if (!pose.position.allFinite() || !std::isfinite(pose.theta)) throw InvalidArgument("the pose is not finite");
}

}  // namespace

namespace {

bool strictly_inside(const Point2& p, const Box2& b) {
  return (p.array() > b.min.array()).all() && (p.array() < b.max.array()).all();
}

}  // namespace

std::optional<CollisionHit> CollisionWorld::Impl::wall_hit(const Point2& p) const {
  if (bounds && !strictly_inside(p, *bounds)) return CollisionHit{true, std::nullopt, "bounds"};
  if (enclosed && !strictly_inside(p, *enclosed)) return CollisionHit{true, std::nullopt, "enclosure"};
  return std::nullopt;
}

std::optional<CollisionHit> CollisionWorld::Impl::obstacle_hit(Object& part) const {
  CollideData data;
  data.robot_piece = &part;
  manager.collide(&part, &data, collide_callback);
  if (!data.hit) return std::nullopt;
  const Tag& tag = tag_of(data.hit);
  return CollisionHit{true, tag.obstacle, tag.what};
}

void CollisionWorld::Impl::lower_to_nearest(Part& part, Clearance& out) const {
  DistanceData data;
  data.rings = &rings;
  data.part = &part;
  manager.distance(&part, &data, distance_callback);
  if (data.nearest && data.best < out.distance) {
    const Tag& tag = tag_of(data.nearest);
    out = {data.best, tag.obstacle, tag.what};
  }
}

namespace {

Clearance unbounded() { return {std::numeric_limits<double>::infinity(), std::nullopt, {}}; }

}  // namespace

namespace {

// A rigid robot's convex pieces placed at a pose.
std::vector<Part> placed_pieces(const CollisionRobot::Impl& r, const Pose2& pose) {
  const Eigen::Matrix2d turn = turn_matrix(pose.theta);
  const fcl::Transform3<double> where = transform_of(turn, pose.position);
  std::vector<Part> out;
  out.reserve(r.pieces.size());
  for (std::size_t k = 0; k < r.pieces.size(); ++k) {
    std::vector<Point2> ring;
    ring.reserve(r.rings[k].size());
    for (const Point2& v : r.rings[k]) ring.push_back(turn * v + pose.position);
    out.emplace_back(r.pieces[k], where, std::move(ring), r.half_height);
  }
  return out;
}

}  // namespace

CollisionHit CollisionWorld::Impl::pieces_hit(std::vector<Part>& parts) const {
  if (bounds || enclosed) {
    for (const Part& part : parts) {
      for (const Point2& p : part.ring()) {
        if (auto hit = wall_hit(p)) return *hit;
      }
    }
  }
  for (Part& part : parts) {
    if (auto hit = obstacle_hit(part)) return *hit;
  }
  return {};
}

CollisionHit CollisionWorld::collides(const CollisionRobot& robot, const Pose2& pose) const {
  require_rigid(robot);
  require_finite(pose);
  std::vector<Part> parts = placed_pieces(robot.impl(), pose);
  return impl_->pieces_hit(parts);
}

std::vector<bool> CollisionWorld::collides(const CollisionRobot& robot, const std::vector<Pose2>& poses) const {
  std::vector<bool> out;
  out.reserve(poses.size());
  for (const Pose2& p : poses) out.push_back(collides(robot, p).colliding);
  return out;
}

Clearance CollisionWorld::clearance(const CollisionRobot& robot, const Pose2& pose) const {
  require_rigid(robot);
  require_finite(pose);
  // One placement serves the collision test and the distances (a certified walk asks this at
  // every step).
  std::vector<Part> parts = placed_pieces(robot.impl(), pose);
  if (const CollisionHit hit = impl_->pieces_hit(parts); hit.colliding) return {0.0, hit.obstacle, hit.what};
  Clearance out = unbounded();
  for (Part& part : parts) impl_->lower_to_nearest(part, out);
  return out;
}

// --- points ------------------------------------------------------------------------------

namespace {

// The geometry a point robot's part carries: never handed to FCL's narrowphase (the point
// queries test the obstacles' rings themselves), but the broadphase asks every object for one.
const std::shared_ptr<Geometry>& point_geometry() {
  static const std::shared_ptr<Geometry> box = [] {
    auto b = std::make_shared<fcl::Box<double>>(0, 0, 0);
    b->computeLocalAABB();
    return b;
  }();
  return box;
}

// Whether p lies in or on the convex counter-clockwise ring.
bool in_convex(const Point2& p, const std::vector<Point2>& ring) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (cross(ring[(i + 1) % ring.size()] - ring[i], p - ring[i]) < 0) return false;
  }
  return true;
}

struct PointData {
  const std::vector<std::vector<Point2>>* rings = nullptr;
  const Part* part = nullptr;
  const Object* hit = nullptr;
};

bool point_callback(Object* a, Object* b, void* data) {
  auto* d = static_cast<PointData*>(data);
  const Object* other = a == d->part ? b : a;
  const std::size_t index = reinterpret_cast<std::size_t>(other->getUserData()) - 1;
  if (!in_convex(d->part->ring().front(), (*d->rings)[index])) return false;
  d->hit = other;
  return true;
}

Part point_part(const Point2& p) {
  if (!p.allFinite()) throw InvalidArgument("the point is not finite");
  return Part(point_geometry(), transform_of(Eigen::Matrix2d::Identity(), p), {p}, kRobotHalfHeight);
}

}  // namespace

CollisionHit CollisionWorld::collides(const Point2& p) const {
  Part part = point_part(p);
  if (auto hit = impl_->wall_hit(p)) return *hit;
  PointData data;
  data.rings = &impl_->rings;
  data.part = &part;
  impl_->manager.collide(&part, &data, point_callback);
  if (!data.hit) return {};
  const Tag& tag = impl_->tag_of(data.hit);
  return {true, tag.obstacle, tag.what};
}

Clearance CollisionWorld::clearance(const Point2& p) const {
  if (const CollisionHit hit = collides(p); hit.colliding) return {0.0, hit.obstacle, hit.what};
  Part part = point_part(p);
  Clearance out = unbounded();
  impl_->lower_to_nearest(part, out);
  return out;
}

// --- chains ------------------------------------------------------------------------------

std::vector<std::pair<Point2, Point2>> chain_link_ends(const std::vector<ChainLink>& links, const ChainPose& pose) {
  if (pose.joints.size() != links.size()) {
    throw InvalidArgument("the chain has " + std::to_string(links.size()) + " links but the pose gives " +
                          std::to_string(pose.joints.size()) + " joint angles");
  }
  std::vector<std::pair<Point2, Point2>> out;
  Point2 at = pose.base.position;
  double heading = pose.base.theta;
  for (std::size_t i = 0; i < links.size(); ++i) {
    heading += pose.joints[i];
    const Point2 end = at + turn_matrix(heading).col(0) * links[i].length;
    out.emplace_back(at, end);
    at = end;
  }
  return out;
}

namespace {

// The chain's links placed at a pose, after checking the pose: made once per pose for every
// query.
PlacedChain placed_links(const CollisionRobot& robot, const ChainPose& pose) {
  if (!robot.is_chain()) throw InvalidArgument("a ChainPose places a chain; this robot is rigid");
  const std::vector<ChainLink>& links = robot.links();
  if (pose.joints.size() != links.size()) {
    throw InvalidArgument("the chain has " + std::to_string(links.size()) + " links but the pose gives " +
                          std::to_string(pose.joints.size()) + " joint angles");
  }
  if (!pose.base.position.allFinite() || !std::isfinite(pose.base.theta)) throw InvalidArgument("the chain's base pose is not finite");
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (!std::isfinite(pose.joints[i])) throw InvalidArgument("joint angle " + std::to_string(i + 1) + " is not finite");
  }
  PlacedChain out;
  out.links.reserve(links.size());
  Point2 at = pose.base.position;
  double heading = pose.base.theta;
  for (std::size_t i = 0; i < links.size(); ++i) {
    heading += pose.joints[i];
    const Eigen::Matrix2d turn = turn_matrix(heading);
    const Point2 along = turn.col(0) * links[i].length, across = turn.col(1) * (links[i].width / 2);
    const Point2 end = at + along;
    std::vector<Point2> ring;
    if (links[i].width > 0) {
      ring = {at - across, end - across, end + across, at + across};
    } else {
      ring = {at, end};
    }
    out.links.emplace_back(robot.impl().pieces[i], transform_of(turn, at + along / 2), std::move(ring), robot.impl().half_height);
    at = end;
  }
  return out;
}


}  // namespace

CollisionHit CollisionWorld::Impl::chain_hit(PlacedChain& chain) const {
  // The walls first (every link corner strictly inside the bounds), then the obstacles, then
  // the links against each other.
  if (bounds || enclosed) {
    for (const Part& link : chain.links) {
      for (const Point2& c : link.ring()) {
        if (auto hit = wall_hit(c)) return *hit;
      }
    }
  }
  for (Part& part : chain.links) {
    if (auto hit = obstacle_hit(part)) return *hit;
  }
  // Self-collision between links that do not share a joint: the pairs whose boxes overlap, found
  // by sorting the boxes along x and sweeping (n log n plus the overlapping pairs, not n²).
  const fcl::CollisionRequest<double> request;
  std::vector<Part>& parts = chain.links;
  std::vector<std::size_t> order(parts.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return parts[a].getAABB().min_.x() < parts[b].getAABB().min_.x(); });
  std::optional<std::pair<std::size_t, std::size_t>> first;  // the hit pair with the least indices
  for (std::size_t u = 0; u < order.size(); ++u) {
    const fcl::AABB<double>& box = parts[order[u]].getAABB();
    for (std::size_t v = u + 1; v < order.size() && parts[order[v]].getAABB().min_.x() <= box.max_.x(); ++v) {
      const std::size_t i = std::min(order[u], order[v]), j = std::max(order[u], order[v]);
      if (j < i + 2 || !box.overlap(parts[order[v]].getAABB())) continue;
      if (first && std::pair{i, j} >= *first) continue;
      fcl::CollisionResult<double> result;
      fcl::collide(&parts[i], &parts[j], request, result);
      if (result.isCollision()) first = std::pair{i, j};
    }
  }
  if (first) return {true, std::nullopt, "links " + std::to_string(first->first + 1) + " and " + std::to_string(first->second + 1)};
  return {};
}

Clearance CollisionWorld::Impl::chain_clearance(PlacedChain& chain) const {
  if (const CollisionHit hit = chain_hit(chain); hit.colliding) return {0.0, hit.obstacle, hit.what};
  Clearance out = unbounded();
  for (Part& part : chain.links) lower_to_nearest(part, out);
  return out;
}

CollisionHit CollisionWorld::collides(const CollisionRobot& robot, const ChainPose& pose) const {
  PlacedChain chain = placed_links(robot, pose);
  return impl_->chain_hit(chain);
}

Clearance CollisionWorld::clearance(const CollisionRobot& robot, const ChainPose& pose) const {
  PlacedChain chain = placed_links(robot, pose);
  return impl_->chain_clearance(chain);
}

// --- motions -----------------------------------------------------------------------------

namespace {

constexpr double kTooClose = 1e-9;  // certified mode: closer than this to contact is a collision
// Certified mode: a motion that needs more states than this (it grazes something: the steps
// shrink with the clearance) is refused, conservatively, rather than walked in ever smaller
// steps (a motion grazing a wall at 1e-8 took 6e8 checks). Unlike a floor on the step, this
// lets a motion start or end at a state close to contact and move away from it.
constexpr std::size_t kMostCertifiedChecks = 100000;
// Discrete mode: more states than this for one motion is a resolution error, not a check.
constexpr double kMostSteps = 1e7;

std::size_t discrete_steps(double distance, double resolution) {
  if (!(resolution > 0) || !std::isfinite(resolution)) throw InvalidArgument("the motion resolution must be positive");
  const double steps = std::ceil(distance / resolution);
  if (!(steps <= kMostSteps)) {
    throw InvalidArgument("the motion needs more than 10^7 states at resolution " + std::to_string(resolution));
  }
  return std::max<std::size_t>(1, static_cast<std::size_t>(steps));
}

// The turn from a to b the shorter way.
double turn_between(double a, double b) {
  // In [-π, π]; a half turn exactly keeps the sign of b - a, as OMPL's SO(2) interpolation
  // does (so the motion a planner asks about is the one checked).
  return std::remainder(b - a, 2 * M_PI);
}

Pose2 between(const Pose2& a, const Pose2& b, double s) {
  return {a.position + (b.position - a.position) * s, a.theta + turn_between(a.theta, b.theta) * s};
}

ChainPose between(const ChainPose& a, const ChainPose& b, double s) {
  ChainPose out{between(a.base, b.base, s), a.joints};
  for (std::size_t i = 0; i < out.joints.size(); ++i) out.joints[i] += turn_between(a.joints[i], b.joints[i]) * s;
  return out;
}

// Walks a motion: `bad(s)` answers whether the state at s collides (and what it hits);
// `free_step(s, near)` (certified) gives how far s may advance with no collision possible and
// sets `near` to what limits the step, or returns a negative value when the state is too close
// to contact. Discrete: `steps` equal steps.
template <class Bad, class FreeStep>
MotionResult walk(MotionCheck mode, std::size_t steps, Bad bad, FreeStep free_step) {
  MotionResult r;
  if (mode == MotionCheck::discrete) {
    for (std::size_t i = 0; i <= steps; ++i) {
      const double s = static_cast<double>(i) / static_cast<double>(steps);
      ++r.checks;
      if (CollisionHit h = bad(s); h.colliding) {
        r.valid = false;
        r.last_valid = i == 0 ? 0.0 : static_cast<double>(i - 1) / static_cast<double>(steps);
        r.hit = h;
        return r;
      }
    }
    return r;
  }
  double s = 0, last_free = 0;  // last_free: the last state found clear of contact
  for (;;) {
    ++r.checks;
    CollisionHit h;
    const double step = free_step(s, h);
    const bool stuck = s < 1 && (r.checks >= kMostCertifiedChecks || !(std::min(1.0, s + step) > s));
    if (step < 0 || stuck) {
      r.valid = false;
      // The state at s is too close (or the walk too long); the one before it was clear, and so
      // is everything up to it (planners add the state there as a vertex).
      r.last_valid = step < 0 ? last_free : s;
      r.hit = h;
      r.hit.colliding = true;
      return r;
    }
    if (s >= 1) return r;
    last_free = s;
    s = std::min(1.0, s + step);
  }
}

}  // namespace

MotionResult CollisionWorld::motion_valid(const CollisionRobot& robot, const Pose2& a, const Pose2& b, MotionCheck mode,
                                          double resolution) const {
  require_rigid(robot);
  require_finite(a);
  require_finite(b);
  if (!(resolution > 0) || !std::isfinite(resolution)) throw InvalidArgument("the motion resolution must be positive");
  const double moved = (b.position - a.position).norm(), turned = std::fabs(turn_between(a.theta, b.theta));
  const std::size_t steps = discrete_steps(moved + 0.5 * turned, resolution);
  // How far any robot point moves as s goes from 0 to 1.
  const double sweep = moved + robot.radius() * turned;
  return walk(
      mode, steps, [&](double s) { return collides(robot, between(a, b, s)); },
      [&](double s, CollisionHit& near) {
        const Clearance c = clearance(robot, between(a, b, s));
        near = {true, c.obstacle, c.what};  // what it hits, or is nearest
        if (c.distance <= kTooClose) return -1.0;
        return sweep > 0 ? c.distance / sweep : 2.0;
      });
}

MotionResult CollisionWorld::motion_valid(const Point2& a, const Point2& b, MotionCheck mode, double resolution) const {
  if (!(resolution > 0) || !std::isfinite(resolution)) throw InvalidArgument("the motion resolution must be positive");
  point_part(a);  // checks both ends before any work
  point_part(b);
  const double moved = (b - a).norm();
  const std::size_t steps = discrete_steps(moved, resolution);
  auto at = [&](double s) { return Point2(a + (b - a) * s); };
  return walk(
      mode, steps, [&](double s) { return collides(at(s)); },
      [&](double s, CollisionHit& near) {
        const Clearance c = clearance(at(s));
        near = {true, c.obstacle, c.what};
        if (c.distance <= kTooClose) return -1.0;
        return moved > 0 ? c.distance / moved : 2.0;
      });
}

MotionResult CollisionWorld::motion_valid(const CollisionRobot& robot, const ChainPose& a, const ChainPose& b,
                                          MotionCheck mode, double resolution) const {
  if (!(resolution > 0) || !std::isfinite(resolution)) throw InvalidArgument("the motion resolution must be positive");
  placed_links(robot, a);  // checks both poses before any work
  placed_links(robot, b);
  const std::vector<ChainLink>& links = robot.links();
  const double moved = (b.base.position - a.base.position).norm();
  const double base_turn = std::fabs(turn_between(a.base.theta, b.base.theta));
  std::vector<double> turns;
  double distance = moved + 0.5 * base_turn;
  for (std::size_t i = 0; i < links.size(); ++i) {
    turns.push_back(std::fabs(turn_between(a.joints[i], b.joints[i])));
    distance += turns.back();
  }
  // sweeps[i]: how far any point of link i can move as s goes from 0 to 1. A point of link i lies
  // within (L_k + … + L_i + w_i / 2) of joint k, and within the same with k = 0 of the base.
  std::vector<double> sweeps;
  for (std::size_t i = 0; i < links.size(); ++i) {
    double reach = links[i].width / 2, bound = moved;
    for (std::size_t k = i + 1; k-- > 0;) {
      reach += links[k].length;
      bound += turns[k] * reach;
    }
    bound += base_turn * reach;
    sweeps.push_back(bound);
  }
  const std::size_t steps = discrete_steps(distance, resolution);
  return walk(
      mode, steps, [&](double s) { return collides(robot, between(a, b, s)); },
      [&](double s, CollisionHit& near) {
        // One placement of the links serves the walls, the obstacles, the clearances and the
        // self-distances.
        PlacedChain chain = placed_links(robot, between(a, b, s));
        if (CollisionHit h = impl_->chain_hit(chain); h.colliding) {
          near = h;
          return -1.0;
        }
        // Each link may move as far as its own clearance allows: link i needs clearance_i /
        // sweeps[i] of s to reach an obstacle; two links that do not share a joint need their
        // distance over the sum of their sweeps to meet. A link or pair that does not move
        // still counts as colliding when nearer than kTooClose.
        double step = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < chain.links.size(); ++i) {
          Clearance c = unbounded();
          impl_->lower_to_nearest(chain.links[i], c);
          const double limit = sweeps[i] > 0 ? c.distance / sweeps[i] : std::numeric_limits<double>::infinity();
          if (c.distance <= kTooClose || limit < step) near = {true, c.obstacle, c.what};
          if (c.distance <= kTooClose) return -1.0;
          step = std::min(step, limit);
        }
        for (std::size_t i = 0; i < chain.links.size(); ++i) {
          const fcl::AABB<double>& box = chain.links[i].getAABB();
          for (std::size_t j = i + 2; j < chain.links.size(); ++j) {
            const double rate = sweeps[i] + sweeps[j];
            const double apart = box.distance(chain.links[j].getAABB());
            if (apart > kTooClose && !(apart < step * rate)) continue;  // cannot be nearer
            const double d = ring_distance(chain.links[i].ring(), chain.links[j].ring());
            const double limit = rate > 0 ? d / rate : std::numeric_limits<double>::infinity();
            if (d <= kTooClose || limit < step) {
              near = {true, std::nullopt, "links " + std::to_string(i + 1) + " and " + std::to_string(j + 1)};
            }
            if (d <= kTooClose) return -1.0;
            step = std::min(step, limit);
          }
        }
        return std::isfinite(step) ? step : 2.0;
      });
}

}  // namespace cspace
