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
#include <vector>

namespace cspace {

/// A rigid planar robot prepared for collision checks: its outline (body frame, reference
/// point at the origin) split into convex pieces (CGAL's approximate convex partition,
/// Hertel–Mehlhorn), each an FCL convex prism. Immutable; cheap to copy (shared geometry).
class CSPACE_EXPORT CollisionRobot {
 public:
  /// The robot of a scene (`robot` statement, `--robot FILE`). InvalidArgument for a point
  /// robot (no outline): check a point with CollisionWorld::locate-style queries instead.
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
  bool colliding = false;               ///< the robot overlaps or touches something
  std::optional<std::size_t> obstacle;  ///< index in Scene::obstacles when an obstacle was hit
  std::string what;                     ///< the obstacle's name, "bounds", "enclosure"; empty when free
};

/// The distance from a robot to the nearest thing it could hit.
struct Clearance {
  double distance = 0.0;                ///< 0 when touching or colliding (world units)
  std::optional<std::size_t> obstacle;  ///< index of the nearest obstacle, if an obstacle
  std::string what;                     ///< its name, "bounds" or "enclosure"
};

/// A scene as FCL collision geometry, built once: rectangles are FCL boxes, other polygons
/// (non-convex ones and ones with holes too) convex pieces (CGAL's convex partition, or its
/// constrained Delaunay triangulation for polygons with holes) as FCL convex prisms, the bounds
/// and a `.poly` map's enclosures become walls outside the free region, all in one FCL dynamic
/// AABB-tree broadphase manager. Obstacles are extruded in z far beyond any in-plane size, the
/// robot less, so FCL never finds contact along z.
///
/// Queries are const and may run from several threads at once on one world (each uses its own
/// FCL objects for the robot). Distances use FCL's independent GJK solver (`GST_INDEP`): the
/// default libccd one gets box–box distance wrong (FCL issue 508).
class CSPACE_EXPORT CollisionWorld {
 public:
  /// The world of `scene` (its obstacles, bounds and enclosures; its robot is not part of it).
  explicit CollisionWorld(const Scene& scene);
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// Whether `robot` at `pose` (radians) overlaps or touches an obstacle or a wall, and what.
  /// A pose beyond the bounds collides with the bounds.
  CollisionHit collides(const CollisionRobot& robot, const Pose2& pose) const;
  /// collides() for many poses: one verdict each, in order.
  std::vector<bool> collides(const CollisionRobot& robot, const std::vector<Pose2>& poses) const;
  /// Distance from `robot` at `pose` to the nearest obstacle or wall; 0 when colliding.
  Clearance clearance(const CollisionRobot& robot, const Pose2& pose) const;

  /// Number of FCL objects in the world (boxes, convex pieces, wall pieces).
  std::size_t objects() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cspace
