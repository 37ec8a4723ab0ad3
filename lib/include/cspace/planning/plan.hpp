// SPDX-License-Identifier: MIT
// Sampling-based planning with OMPL for point, rigid and chain robots (the cspace::planning
// library). No OMPL type appears here; cspace/planning/ompl.hpp adapts to OMPL for users who
// write OMPL code themselves.
#pragma once

#include <cspace/collision.hpp>
#include <cspace/planning/export.hpp>
#include <cspace/scene.hpp>

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cspace::planning {

/// Which robot a problem plans for, and so what its states are.
enum class RobotKind {
  point,  ///< a point in R²: states [x, y]
  rigid,  ///< a box or polygon in SE(2): states [x, y, theta] (radians)
  chain,  ///< a planar chain on a fixed base: states [joint 1, …, joint n] (radians, in [-π, π])
};

/// One state: see RobotKind for its coordinates.
using State = std::vector<double>;

/// A planning problem: a collision world built once from a scene, a robot, its start and goal,
/// and the state space's bounds (the scene's bounds, else its extent; joints in [-π, π] with
/// wrap-around, as OMPL's kinematic-chain demo defines the chain's space). Immutable; cheap to
/// copy (shared world).
class CSPACE_PLANNING_EXPORT Problem {
 public:
  /// A point robot from `start` to `goal`. InvalidArgument when either collides (naming what it
  /// hits) or the scene has neither bounds nor obstacles to bound the plane.
  static Problem point(const Scene& scene, const Point2& start, const Point2& goal);
  /// A rigid robot (box or polygon) from `start` to `goal` (radians). InvalidArgument as above.
  static Problem rigid(const Scene& scene, const CollisionRobot& robot, const Pose2& start, const Pose2& goal);
  /// A chain on the fixed base `base` from joint angles `start` to `goal` (radians, one per
  /// link). InvalidArgument when the robot is not a chain, a count differs, or either collides.
  static Problem chain(const Scene& scene, const CollisionRobot& robot, const Pose2& base, const State& start,
                       const State& goal);

  RobotKind kind() const;
  const CollisionWorld& world() const;
  /// The robot (a point problem has none: InvalidArgument).
  const CollisionRobot& robot() const;
  const State& start() const;
  const State& goal() const;
  /// The chain's fixed base (the origin for other kinds).
  const Pose2& base() const;
  /// Lower and upper bounds of the position (x, y); for a chain, of the plane it moves in.
  const Box2& bounds() const;
  /// Number of state coordinates.
  std::size_t dimension() const;

  /// Whether a state collides, and with what. Here and below, InvalidArgument for a state
  /// without dimension() coordinates.
  CollisionHit collides(const State& s) const;
  /// Whether the straight motion from `a` to `b` is free (the motion the planners check: linear
  /// positions, the heading and joints the shorter way round).
  MotionResult motion_valid(const State& a, const State& b, MotionCheck mode, double resolution) const;
  /// The length of the straight motion in the planning space's metric: Euclidean for a point,
  /// |Δp| + 0.5 |Δθ| for SE(2) (OMPL's), Σ over the link ends of how far each moves for a chain
  /// (OMPL's kinematic-chain demo's).
  double distance(const State& a, const State& b) const;

  struct Impl;  ///< private
  const Impl& impl() const { return *impl_; }

 private:
  explicit Problem(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

/// How a plan ended.
enum class PlanStatus {
  exact,        ///< a path to the goal
  approximate,  ///< the time ran out: a path to the state nearest the goal
  none,         ///< no path at all
};

/// "exact", "approximate" or "none".
CSPACE_PLANNING_EXPORT const char* to_string(PlanStatus status);

/// What to plan with.
struct PlanRequest {
  std::string planner = "RRTConnect";  ///< a name of planner_names()
  double time = 1.0;                   ///< seconds the planner may run, in (0, 1e6]
  /// Seed of OMPL's random generators. OMPL 1.5 takes a seed only before its first generator
  /// exists, so it applies to the first plan of a process only (plan() reports whether it did).
  std::optional<std::uint64_t> seed;
  bool simplify = false;                  ///< shorten the path with OMPL's PathSimplifier
  MotionCheck motion = MotionCheck::certified;  ///< how motions are checked while planning
  /// The discrete check's step, as a fraction of the space's largest extent (OMPL's default 0.01).
  double resolution = 0.01;
  bool keep_graph = false;                  ///< return the planner's graph (PlanResult::graph)
  std::map<std::string, std::string> parameters;  ///< planner parameters by name (e.g. RTP's goal_bias)
};

/// A plan. Every path is re-checked motion by motion with the certified check before it is
/// reported; one that fails (a discrete plan can step over a thin wall) is not: the status is
/// then none and the path is in `rejected_path`.
struct PlanResult {
  PlanStatus status = PlanStatus::none;
  std::string planner;
  double seconds = 0.0;          ///< time spent in the planner's solve
  double simplify_seconds = 0.0;
  std::vector<State> path;       ///< start first; each straight motion between neighbours is checked
  double length = 0.0;           ///< of `path`, in the space's metric
  double unsimplified_length = 0.0;  ///< before simplification (= length without it)
  std::vector<State> unsimplified_path;  ///< the planner's path before simplification (= path without it)
  bool certified = false;        ///< the path passed the certified re-check
  double goal_distance = 0.0;    ///< from the path's last state to the goal (0 when exact), space metric
  /// The planner's path when it failed the certified re-check (status is then none and `path`
  /// empty): a discrete plan that stepped through a thin obstacle.
  std::vector<State> rejected_path;
  std::size_t graph_states = 0;  ///< vertices of the planner's graph
  std::size_t graph_edges = 0;   ///< edges of the planner's graph
  std::size_t state_checks = 0;  ///< state validity checks made while planning
  std::size_t motion_checks = 0; ///< motions checked while planning
  std::size_t motion_states = 0; ///< states those motion checks examined
  bool seeded = false;           ///< the request's seed took effect
  std::uint64_t seed = 0;        ///< the seed OMPL used
  /// The planner's graph when asked for (PlanRequest::keep_graph): its edges as state pairs.
  std::vector<std::pair<State, State>> graph;
};

/// The planners plan() knows: every geometric planner of OMPL 1.5.2 that solves these problems,
/// and RTP (cspace's random tree planner).
CSPACE_PLANNING_EXPORT std::vector<std::string> planner_names();

/// Plans `problem` with `request`. InvalidArgument for an unknown planner (the message lists
/// the known ones), a bad parameter, or a time that is not positive.
CSPACE_PLANNING_EXPORT PlanResult plan(const Problem& problem, const PlanRequest& request);

/// Turns OMPL's console messages (its Debug and Info lines on stderr) off, or back on.
CSPACE_PLANNING_EXPORT void quiet_ompl(bool quiet = true);

/// Sets the seed of OMPL's random generators; true when it took effect (only before OMPL has
/// made its first generator in this process).
CSPACE_PLANNING_EXPORT bool seed_ompl(std::uint64_t seed);

}  // namespace cspace::planning
