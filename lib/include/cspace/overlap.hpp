// SPDX-License-Identifier: MIT
// Overlap analysis: which obstacles meet in the workspace, which C-obstacles meet, and which
// passages between obstacles are closed for a robot.
#pragma once

#include <cspace/export.hpp>
#include <cspace/minkowski.hpp>
#include <cspace/region.hpp>
#include <cspace/scene.hpp>

#include <vector>

namespace cspace {

/// What to analyse.
struct OverlapOptions {
  /// Robot headings in degrees; one C-space analysis per heading. Default: heading 0.
  std::vector<double> thetas_degrees{0.0};
};

/// Two obstacles, how they meet in the workspace and, per heading, in C-space.
struct PairOverlap {
  std::size_t a = 0;              ///< index of the first obstacle (a < b)
  std::size_t b = 0;              ///< index of the second obstacle
  Relation workspace;             ///< A against B
  std::vector<Relation> cspace;   ///< Q_A against Q_B, one per heading (options order)

  /// True at heading `k` when A and B are disjoint but their C-obstacles meet: the robot at
  /// that heading cannot pass between them (touching: it fits only with zero clearance).
  bool closed_passage(std::size_t k) const {
    return workspace.contact == Contact::disjoint && cspace[k].contact != Contact::disjoint;
  }
  /// True when the passage is closed at some heading but open (C-obstacles disjoint) at another.
  CSPACE_EXPORT bool opens_at_some_heading() const;
};

/// The result of analyse_overlaps().
struct OverlapAnalysis {
  std::vector<double> thetas_degrees;          ///< the headings analysed
  std::vector<ExactRotation> rotations;        ///< the exact rotation used for each heading
  std::vector<std::vector<Region>> cobstacles; ///< [heading][obstacle]
  /// Every pair whose workspace or C-space relation is not `disjoint` at some heading, ordered
  /// by (a, b). Pairs not listed are disjoint in the workspace and at every heading.
  std::vector<PairOverlap> pairs;
  std::size_t obstacle_count = 0;     ///< obstacles in the scene
  std::size_t candidate_pairs = 0;    ///< pairs the bounding-box broad phase passed on
};

/// Analyses every pair of obstacles of `scene` for `robot` (body frame; no vertices for a
/// point robot). Candidate pairs come from a bounding-box broad phase (CGAL box_intersection_d,
/// O((n + k) log n) for k candidates) over the obstacles and over each heading's C-obstacles;
/// only candidates are classified exactly. Property: A ∩ B ≠ ∅ implies Q_A ∩ Q_B ≠ ∅.
CSPACE_EXPORT OverlapAnalysis analyse_overlaps(const Scene& scene, const Polygon& robot,
                                               const OverlapOptions& options = {});

}  // namespace cspace
