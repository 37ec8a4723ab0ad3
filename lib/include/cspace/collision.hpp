// SPDX-License-Identifier: MIT
// Collision checking of planar robots against a scene, with FCL (kept inside the library: no FCL
// type appears here).
#pragma once

#include <cspace/export.hpp>
#include <cspace/polygon.hpp>
#include <cspace/scene.hpp>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cspace {

/// One link of a planar kinematic chain.
struct ChainLink {
  double length = 1.0;  ///< along the link (world units, finite, > 0)
  double width = 0.0;   ///< across it (finite, >= 0); 0: a line segment, as in OMPL's kinematic-chain demo
};

/// Where a chain stands: its base pose and one joint angle per link (radians). Link i points
/// along the base heading plus joints[0] + … + joints[i]: each joint turns its link relative to
/// the previous one (the first relative to the base heading). Link 0 starts at the base.
struct ChainPose {
  Pose2 base;                 ///< position and heading of the chain's base
  std::vector<double> joints; ///< radians, one per link
};

/// Where each link of a chain at `pose` lies: its two ends, base first (link i from ends[i].first
/// to ends[i].second), computed as the collision world places the links. InvalidArgument when
/// the joint count is not the link count.
CSPACE_EXPORT std::vector<std::pair<Point2, Point2>> chain_link_ends(const std::vector<ChainLink>& links, const ChainPose& pose);

/// A planar robot prepared for collision checks. Rigid: its outline (body frame, reference
/// point at the origin) split into convex pieces (CGAL's approximate convex partition,
/// Hertel–Mehlhorn), each an FCL convex prism. Chain: one FCL box per link. Immutable; cheap
/// to copy (shared geometry).
class CSPACE_EXPORT CollisionRobot {
 public:
  /// A planar chain; InvalidArgument for no links, or a length or width that is not finite,
  /// a length not positive or a width negative.
  static CollisionRobot chain(const std::vector<ChainLink>& links);
  /// True for a chain.
  bool is_chain() const;
  /// The chain's links (empty for a rigid robot).
  const std::vector<ChainLink>& links() const;

  /// The robot of a scene (`robot` statement, `--robot FILE`). InvalidArgument for a point
  /// robot (no outline): check a point with CollisionWorld::locate-style queries instead, or for
  /// an outline that is not a valid polygon.
  static CollisionRobot rigid(const Robot& robot);
  /// A W × H box centred on its reference point (`--robot-rect W H`); InvalidArgument unless
  /// both are finite and positive.
  static CollisionRobot box(double width, double height);

  /// The robot's name ("rect" for a box).
  const std::string& name() const;
  /// Number of convex pieces.
  std::size_t pieces() const;
  /// The largest distance of a robot point from its reference point (for motion bounds).
  double radius() const;

  struct Impl;  ///< private
  /// Private: the geometry, for the collision world.
  const Impl& impl() const { return *impl_; }

 private:
  explicit CollisionRobot(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

/// What a query hit: nothing, an obstacle (by index and name), or the workspace's walls (the
/// bounds, or a `.poly` map's enclosures).
struct CollisionHit {
  bool colliding = false;               ///< the robot overlaps something (see CollisionWorld::collides)
  std::optional<std::size_t> obstacle;  ///< index in Scene::obstacles when an obstacle was hit
  std::string what;                     ///< the obstacle's name, "bounds", "enclosure"; empty when free
};

/// The distance from a robot to the nearest thing it could hit.
struct Clearance {
  double distance = 0.0;                ///< 0 when touching or colliding (world units)
  std::optional<std::size_t> obstacle;  ///< index of the nearest obstacle, if an obstacle
  std::string what;                     ///< its name, "bounds" or "enclosure"
};

/// How CollisionWorld::motion_valid checks a straight motion.
enum class MotionCheck {
  /// States `resolution` apart along the motion (as OMPL's DiscreteMotionValidator): fast, but
  /// an obstacle thinner than the step can be stepped over.
  discrete,
  /// Certified: from each state, a step no longer than its clearance divided by a bound on how
  /// far any robot point moves per unit of motion, so no collision is missed however thin the
  /// obstacle. A state closer than 1e-9 to contact counts as colliding, and a motion that would
  /// need more than 10^5 steps (it grazes something, nearer than about 10^-5 of how far it
  /// sweeps) is refused, conservatively.
  certified,
};

/// The verdict on a motion.
struct MotionResult {
  bool valid = true;         ///< no state of the motion collides
  std::size_t checks = 0;    ///< collision and clearance queries made
  double last_valid = 1.0;   ///< fraction of the motion checked free before the first bad state (1 when valid)
  CollisionHit hit;          ///< what that state hits
};

/// A scene as FCL collision geometry, built once: rectangles are FCL boxes, other polygons
/// (non-convex ones and ones with holes too) convex pieces (CGAL's convex partition, or its
/// constrained Delaunay triangulation for polygons with holes) as FCL convex prisms, the bounds
/// and a `.poly` map's enclosures become walls outside the free region, all in one FCL dynamic
/// AABB-tree broadphase manager. Obstacles are extruded in z far beyond any in-plane size, the
/// robot less, so FCL never finds contact along z.
///
/// Queries are const and may run from several threads at once on one world (each uses its own
/// FCL objects for the robot and never writes shared geometry). Distances are measured in the
/// plane from the pieces' vertices, with FCL's broadphase choosing the candidates: FCL 0.7's GJK
/// solvers get box and prism distances wrong (libccd: FCL issue 508; the independent solver
/// overestimates on some poses), and an overestimate would make certified motions unsafe.
class CSPACE_EXPORT CollisionWorld {
 public:
  /// The world of `scene` (its obstacles, bounds and enclosures; its robot is not part of it).
  explicit CollisionWorld(const Scene& scene);
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// Whether `robot` at `pose` (radians) overlaps an obstacle or a wall, and what. A pose beyond
  /// the bounds collides with the bounds. FCL decides in doubles: a robot that exactly touches
  /// an obstacle (a contact of zero area) may be reported either way; clearance() is 0 there,
  /// and relate() on the exact polygons tells touching from overlapping. InvalidArgument for a
  /// pose that is not finite (here and in clearance() and motion_valid()).
  CollisionHit collides(const CollisionRobot& robot, const Pose2& pose) const;
  /// collides() for many poses: one verdict each, in order.
  std::vector<bool> collides(const CollisionRobot& robot, const std::vector<Pose2>& poses) const;
  /// Distance from `robot` at `pose` to the nearest obstacle or wall; 0 when colliding.
  Clearance clearance(const CollisionRobot& robot, const Pose2& pose) const;

  /// Whether the point `p` lies in (or on) an obstacle or beyond (or on) a wall: a point robot.
  /// InvalidArgument when `p` is not finite.
  CollisionHit collides(const Point2& p) const;
  /// Distance from the point `p` to the nearest obstacle or wall; 0 when it collides.
  Clearance clearance(const Point2& p) const;
  /// Whether the segment from `a` to `b` is free for a point robot; `resolution` is the discrete
  /// mode's step (world units), the certified mode steps by the clearance.
  MotionResult motion_valid(const Point2& a, const Point2& b, MotionCheck mode, double resolution = 0.01) const;

  /// Whether a chain at `pose` hits an obstacle or a wall (`what` names it) or itself: two
  /// links that are not neighbours overlap or touch (`what` = "links I and J", 1-based).
  /// InvalidArgument when `robot` is not a chain, the joint count is not its link count, or an
  /// angle or the base is not finite.
  CollisionHit collides(const CollisionRobot& robot, const ChainPose& pose) const;
  /// Distance from a chain at `pose` to the nearest obstacle or wall (not to itself); 0 when
  /// it collides (with anything, itself included).
  Clearance clearance(const CollisionRobot& robot, const ChainPose& pose) const;

  /// Whether the straight motion from `a` to `b` is free: positions move linearly, the heading
  /// turns the shorter way. `resolution` is the discrete mode's step in the distance
  /// |Δposition| + 0.5 |Δheading| (OMPL's SE(2) metric); the certified mode steps by
  /// clearance / (|Δposition| + radius · |Δheading|). InvalidArgument unless resolution > 0, or
  /// when the discrete mode would need more than 10^7 states.
  MotionResult motion_valid(const CollisionRobot& robot, const Pose2& a, const Pose2& b, MotionCheck mode,
                            double resolution = 0.01) const;
  /// The same for a chain: base as above, every joint the shorter way round (wrap-around, as in
  /// OMPL's kinematic-chain demo); the discrete step is in Σ|Δjoint| + |Δbase| + 0.5 |Δheading|.
  /// The certified step bounds each link point's motion by |Δbase| plus, for the base heading
  /// and every joint before it, the turn times that point's distance from the joint; self-
  /// collision is certified too (non-adjacent links' distance over the sum of their bounds).
  MotionResult motion_valid(const CollisionRobot& robot, const ChainPose& a, const ChainPose& b, MotionCheck mode,
                            double resolution = 0.01) const;

  /// Number of FCL objects in the world (boxes, convex pieces, wall pieces).
  std::size_t objects() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cspace
