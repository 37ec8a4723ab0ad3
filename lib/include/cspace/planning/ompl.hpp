// SPDX-License-Identifier: MIT
// The OMPL adapter: cspace's state spaces, validity checker, motion validator and the RTP
// planner for users who write OMPL code themselves. The one public header with OMPL types.
#pragma once

#include <cspace/planning/plan.hpp>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cspace::planning {

/// The joint space of a planar chain as OMPL's kinematic-chain demo defines it: n joint angles
/// in [-π, π]; the distance is Σ over the link ends of how far each end moves in the plane (the
/// demo's metric, here with each link's own length); interpolation turns every joint the shorter
/// way (wrapping at ±π); the maximum extent is the joint box's diagonal, 2π√n (OMPL's default,
/// which the demo keeps), so the discrete check's resolution means what it means in the demo.
class CSPACE_PLANNING_EXPORT ChainStateSpace : public ompl::base::RealVectorStateSpace {
 public:
  /// n links of length 1/n (the demo's chain).
  explicit ChainStateSpace(unsigned int links);
  /// Links of these lengths (InvalidArgument unless each is positive and finite).
  explicit ChainStateSpace(std::vector<double> lengths);
  double distance(const ompl::base::State* a, const ompl::base::State* b) const override;
  void interpolate(const ompl::base::State* from, const ompl::base::State* to, double t,
                   ompl::base::State* state) const override;
  void enforceBounds(ompl::base::State* state) const override;
  bool equalStates(const ompl::base::State* a, const ompl::base::State* b) const override;
  /// Keeps a default projection registered before setup (RealVectorStateSpace's would replace it).
  void registerProjections() override;
  const std::vector<double>& lengths() const { return lengths_; }

 private:
  std::vector<double> lengths_;
};

/// The state space of `problem`: RealVectorStateSpace(2) for a point, SE2StateSpace for a rigid
/// robot, ChainStateSpace for a chain (with an end-effector projection registered as its
/// default, for the projection-based planners); position bounds from the problem.
CSPACE_PLANNING_EXPORT ompl::base::StateSpacePtr state_space(const Problem& problem);

/// cspace's state of an OMPL state of `problem`'s space, and back.
CSPACE_PLANNING_EXPORT State to_state(const Problem& problem, const ompl::base::State* s);
CSPACE_PLANNING_EXPORT void from_state(const Problem& problem, const State& in, ompl::base::State* out);

/// A validity checker over the collision world: a state is valid when the robot there is free.
/// Counts its checks (thread-safe).
class CSPACE_PLANNING_EXPORT ValidityChecker : public ompl::base::StateValidityChecker {
 public:
  ValidityChecker(const ompl::base::SpaceInformationPtr& si, Problem problem);
  bool isValid(const ompl::base::State* state) const override;
  /// The clearance of the state (0 when colliding).
  double clearance(const ompl::base::State* state) const override;
  std::size_t checks() const { return checks_.load(); }

 private:
  Problem problem_;
  mutable std::atomic<std::size_t> checks_{0};
};

/// A motion validator over the collision world: certified (no collision missed however thin the
/// obstacle) or discrete (OMPL's DiscreteMotionValidator: the end state, then the
/// space->validSegmentCount(s1, s2) - 1 states between, in the space's own metric, so states
/// si->getStateValidityCheckingResolution() × the space's extent apart). Counts motions and the
/// states they examined.
class CSPACE_PLANNING_EXPORT MotionValidator : public ompl::base::MotionValidator {
 public:
  MotionValidator(const ompl::base::SpaceInformationPtr& si, Problem problem, MotionCheck mode);
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;
  std::size_t motions() const { return motions_.load(); }
  std::size_t states() const { return states_.load(); }

 private:
  MotionResult check(const ompl::base::State* s1, const ompl::base::State* s2, bool need_last_valid) const;
  MotionResult discrete(const ompl::base::State* s1, const ompl::base::State* s2, bool in_order) const;
  bool free(const ompl::base::State* s, std::size_t& checks) const;
  Problem problem_;
  MotionCheck mode_;
  mutable std::atomic<std::size_t> motions_{0};
  mutable std::atomic<std::size_t> states_{0};
};

/// Our validity checker and motion validator on `si` (whose space must be state_space(problem)
/// or one like it), and the resolution set to `resolution` of the space's extent.
CSPACE_PLANNING_EXPORT void use_cspace_checks(const ompl::base::SpaceInformationPtr& si, const Problem& problem,
                                              MotionCheck mode, double resolution = 0.01);

/// RTP, the random tree planner of the course the write-up comes from: pick a random vertex of
/// the tree, sample a state (the goal with probability goal_bias), and add it as the vertex's
/// child when the straight motion from the vertex is valid. Exact when a new state satisfies the
/// goal; on timeout, approximate: the path to the tree's state nearest the goal. Progress
/// properties "iterations INTEGER" and "tree size INTEGER"; parameter "goal_bias" (default 0.05).
class CSPACE_PLANNING_EXPORT RTP : public ompl::base::Planner {
 public:
  explicit RTP(const ompl::base::SpaceInformationPtr& si);
  ~RTP() override;
  using ompl::base::Planner::solve;  // solve(seconds) too
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  void setGoalBias(double bias);
  double getGoalBias() const { return goal_bias_; }
  std::size_t iterations() const { return iterations_; }
  std::size_t treeSize() const { return tree_.size(); }

 private:
  struct Vertex {
    ompl::base::State* state = nullptr;
    std::size_t parent = 0;  // index in tree_; the root is its own parent
  };
  void free_tree();
  std::vector<Vertex> tree_;
  std::size_t roots_ = 0;
  std::optional<std::size_t> goal_vertex_;  // the vertex that reached the goal
  double goal_bias_ = 0.05;
  std::size_t iterations_ = 0;
  ompl::base::StateSamplerPtr sampler_;
  ompl::RNG rng_;
};

/// A planner of planner_names() on `si`; InvalidArgument (listing the known names) otherwise.
CSPACE_PLANNING_EXPORT ompl::base::PlannerPtr make_planner(const std::string& name, const ompl::base::SpaceInformationPtr& si);

}  // namespace cspace::planning
