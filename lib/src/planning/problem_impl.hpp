// SPDX-License-Identifier: MIT
// Problem's private state, shared by the planning sources.
#pragma once

#include <cspace/planning/plan.hpp>

#include <cmath>
#include <memory>
#include <optional>
#include <vector>

namespace cspace::planning {

/// The turn from angle a to b the shorter way, in [-π, π]; a half turn exactly keeps the sign of
/// b - a, as the collision world turns and OMPL's SO(2) interpolates.
inline double wrapped(double a, double b) { return std::remainder(b - a, 2 * M_PI); }

/// The chain metric of ChainStateSpace: Σ over the link ends of how far each end moves.
double chain_distance(const std::vector<double>& lengths, const double* a, const double* b);

struct Problem::Impl {
  RobotKind kind = RobotKind::point;
  std::shared_ptr<const CollisionWorld> world;
  std::optional<CollisionRobot> robot;
  State start, goal;
  Pose2 base;
  std::vector<double> lengths;  // a chain's link lengths, for its metric
  Box2 bounds;
  std::shared_ptr<const Scene> scene;  // for the optimality ratio (visibility graphs)

  Pose2 pose(const State& s) const { return Pose2{{s[0], s[1]}, s[2]}; }
  ChainPose chain_pose(const State& s) const { return ChainPose{base, s}; }
  double clearance(const State& s) const;
};

}  // namespace cspace::planning
