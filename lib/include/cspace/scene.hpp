// SPDX-License-Identifier: MIT
// A planning scene: workspace bounds, named obstacles, an optional robot, start and goal.
#pragma once

#include <cspace/exact.hpp>
#include <cspace/export.hpp>
#include <cspace/polygon.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cspace {

/// A named obstacle: a closed polygonal region (with optional holes) of the workspace.
struct Obstacle {
  std::string name;        ///< unique within a scene; no whitespace, no '#'
  PolygonWithHoles shape;  ///< the obstacle region
  friend bool operator==(const Obstacle& a, const Obstacle& b) {
    return a.name == b.name && a.shape == b.shape;
  }
  friend bool operator!=(const Obstacle& a, const Obstacle& b) { return !(a == b); }
};

/// A rigid robot: a simple polygon in its own body frame, with the reference point at the
/// origin. A robot without vertices is a point robot.
struct Robot {
  std::string name;  ///< no whitespace, no '#'
  Polygon shape;     ///< body-frame outline; empty for a point robot
  /// True for a point robot.
  bool is_point() const noexcept { return shape.vertices.empty(); }
  friend bool operator==(const Robot& a, const Robot& b) {
    return a.name == b.name && a.shape == b.shape;
  }
  friend bool operator!=(const Robot& a, const Robot& b) { return !(a == b); }
};

/// Where a statement was read: the file as the caller named it, and the 1-based line and byte
/// column of the statement's first argument. Empty (line 0) for values made in code or taken
/// from a command line.
struct SourceLocation {
  std::string path;      ///< the file name as given to the reader
  std::size_t line = 0;  ///< 1-based line; 0 when not read from a file
  std::size_t column = 0;  ///< 1-based byte column
  /// True when the value was read from a file.
  bool known() const { return line > 0; }
};

/// A start or goal: the robot's reference point and heading. The heading is in degrees,
/// counter-clockwise, as written in scene files (exact); to_pose() converts to radians.
struct Placement {
  Placement() = default;
  /// A placement at `at` with heading `theta` (degrees), read from `from` (if from a file).
  Placement(ExactPoint2 at, Decimal theta = {}, SourceLocation from = {})
      : position(std::move(at)), theta_degrees(std::move(theta)), source(std::move(from)) {}

  ExactPoint2 position;   ///< world position of the robot's reference point
  Decimal theta_degrees;  ///< heading in degrees, counter-clockwise from +x
  SourceLocation source;  ///< where a file gave it (not part of the comparison)
  /// The placement as a Pose2 (radians).
  CSPACE_EXPORT Pose2 to_pose() const;
  friend bool operator==(const Placement& a, const Placement& b) {
    return a.position == b.position && a.theta_degrees == b.theta_degrees;
  }
  friend bool operator!=(const Placement& a, const Placement& b) { return !(a == b); }
};

/// A planar kinematic chain as a scene file gives it (`chain`, `link`, `chain-start`,
/// `chain-goal` statements; see docs/file-formats.md): its base pose, its links, and the joint
/// angles it starts and ends at. Numbers are exact as written; angles in degrees.
struct SceneChain {
  std::string name;                 ///< the chain's name
  ExactPoint2 base;                 ///< base position
  Decimal base_theta_degrees;       ///< base heading, degrees counter-clockwise
  std::vector<Decimal> lengths;     ///< link lengths (> 0), base first
  std::vector<Decimal> widths;      ///< link widths (>= 0; 0 is a segment)
  std::vector<Decimal> start_degrees;  ///< start joint angles, one per link (empty: none given)
  std::vector<Decimal> goal_degrees;   ///< goal joint angles, one per link (empty: none given)
  friend bool operator==(const SceneChain& a, const SceneChain& b) {
    return a.name == b.name && a.base == b.base && a.base_theta_degrees == b.base_theta_degrees &&
           a.lengths == b.lengths && a.widths == b.widths && a.start_degrees == b.start_degrees &&
           a.goal_degrees == b.goal_degrees;
  }
  friend bool operator!=(const SceneChain& a, const SceneChain& b) { return !(a == b); }
};

/// Everything a planning problem is made of. The free workspace is the part of `bounds` (when
/// given) and of the union of `enclosures` (when any are given) outside every obstacle;
/// obstacles are closed sets, so their boundaries are not free, but paths may touch them.
struct Scene {
  std::optional<ExactBox2> bounds;  ///< workspace limits
  std::vector<Polygon> enclosures;  ///< free-region boundaries (the `.poly` format's)
  std::vector<Obstacle> obstacles;  ///< in file order
  std::optional<Robot> robot;       ///< the robot, if the scene names one
  std::optional<Placement> start;   ///< start placement
  std::optional<Placement> goal;    ///< goal placement
  std::optional<SceneChain> chain;  ///< a kinematic chain, if the scene carries one

  /// The obstacle called `name`, or nullptr.
  CSPACE_EXPORT const Obstacle* find_obstacle(std::string_view name) const;

  friend bool operator==(const Scene& a, const Scene& b) {
    return a.bounds == b.bounds && a.enclosures == b.enclosures && a.obstacles == b.obstacles &&
           a.robot == b.robot && a.start == b.start && a.goal == b.goal && a.chain == b.chain;
  }
  friend bool operator!=(const Scene& a, const Scene& b) { return !(a == b); }
};

/// Where a placement sits relative to the scene's free region (decided exactly).
enum class PlacementProblem {
  none,                ///< in the free region or on its boundary
  outside_bounds,      ///< outside `bounds`
  outside_enclosures,  ///< outside every enclosure
  inside_obstacle,     ///< in the interior of an obstacle
};

/// Checks the position of `p` exactly against bounds, enclosures and obstacle interiors.
/// On `inside_obstacle`, `*obstacle` (when given) receives the obstacle's index.
CSPACE_EXPORT PlacementProblem check_placement(const Scene& scene, const ExactPoint2& p,
                                               std::size_t* obstacle = nullptr);

/// Checks a scene built in code the way the readers check files: valid names, unique obstacle
/// names, valid polygons, bounds with min < max, start and goal in the free region. Throws
/// InvalidArgument naming the first problem.
CSPACE_EXPORT void validate(const Scene& scene);

/// A drawing extent: the bounds if given, else the box around enclosures, obstacles, start
/// and goal; a unit box at the origin for an empty scene.
CSPACE_EXPORT Box2 extent(const Scene& scene);

}  // namespace cspace
