// SPDX-License-Identifier: MIT
// Bug 1 and Bug 2 for a point robot with a tactile sensor among polygonal obstacles
// (Lumelsky and Stepanov 1987), in continuous, exact geometry.
#pragma once

#include <cspace/export.hpp>
#include <cspace/polygon.hpp>
#include <cspace/scene.hpp>
#include <cspace/status.hpp>

#include <string>
#include <vector>

namespace cspace {

/// Which Bug algorithm.
enum class BugAlgorithm {
  bug1,  ///< circle the whole obstacle, leave at the boundary point closest to the goal
  bug2,  ///< leave at the first m-line point closer to the goal than the hit point
};

/// Which hand touches the obstacle while following its boundary.
enum class FollowSide {
  left,   ///< the obstacle on the robot's left hand: round it counter-clockwise
  right,  ///< the obstacle on the robot's right hand: round it clockwise
};

/// Options of run_bug().
struct BugOptions {
  BugAlgorithm algorithm = BugAlgorithm::bug2;  ///< Bug 1 or Bug 2
  FollowSide side = FollowSide::left;           ///< following side
};

/// What a Bug run did.
struct BugResult {
  /// found (reached the goal), no_path (the algorithm's failure rule fired: the goal cannot be
  /// reached), start_blocked / goal_blocked (inside an obstacle, or where obstacles meet along
  /// an edge), start_outside / goal_outside (beyond the bounds or enclosures; no trace then).
  PathStatus status = PathStatus::no_path;
  std::string reason;                       ///< why not, when not found
  std::vector<Point2> trace;                ///< the robot's path, start first
  double length = 0.0;                      ///< length of the trace
  std::vector<Point2> hits;                 ///< hit points H1, H2, ... in order
  std::vector<Point2> leaves;               ///< leave points L1, L2, ... in order
  double distance = 0.0;                    ///< D: start-goal distance
  /// P_i of each obstacle met, in order: the length of its whole boundary. Obstacles are the
  /// connected pieces of the outside of the free region (after the union; an obstacle touching
  /// the bounds is one piece with the world beyond them).
  std::vector<double> perimeters;
  std::vector<int> crossings;               ///< n_i: times the m-line crosses obstacle i's boundary
  double bound = 0.0;                       ///< D + 1.5 ΣP_i (Bug 1) or D + 0.5 Σ n_i P_i (Bug 2)
  bool bound_holds = true;                  ///< length <= bound
};

/// Runs Bug 1 or Bug 2 from `start` to `goal` in the scene's free region: obstacles merged by
/// exact union, inside the bounds (or enclosures, or the box around everything grown by one).
/// The robot moves straight toward the goal; on contact it follows the boundary edge by edge
/// (hit and leave points are exact rationals). Both always terminate. A start or goal outside
/// the closed free region is a status (see BugResult::status); a broken internal invariant
/// (the walk losing its way round an obstacle) throws InternalError, never "no path".
CSPACE_EXPORT BugResult run_bug(const Scene& scene, const ExactPoint2& start, const ExactPoint2& goal,
                                const BugOptions& options = {});

}  // namespace cspace
