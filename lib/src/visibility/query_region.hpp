// SPDX-License-Identifier: MIT
// Private (visibility module): a scene's free region as the path engines (the visibility graph
// and the navigation mesh) query it: the C-obstacles, the free region, its boundary, and the
// exact placement of a start or goal with the status and reason of one that is not free.
#pragma once

#include <cspace/scene.hpp>
#include <cspace/status.hpp>

#include "boundary/boundary.hpp"
#include "detail/cobstacle.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cspace::detail {

class QueryRegion {
 public:
  /// The free region of `scene` (bounded as with_workspace() bounds it) for a point, or for
  /// `robot`'s reference point at `theta_degrees` when the robot has vertices.
  QueryRegion(const Scene& scene, const std::optional<Polygon>& robot, double theta_degrees);

  const Scene& scene() const { return scene_; }
  bool cspace() const { return cspace_; }
  const Region& free() const { return free_; }
  const Boundary& outline() const { return *outline_; }

  /// Where a query point lies: its node (wedges copied from the boundary where it lies on it),
  /// or, when it is not in the closed free region, the status and the reason. O(n).
  struct Placed {
    BoundaryNode node;
    PathStatus status = PathStatus::found;
    std::string reason;
    std::optional<std::size_t> obstacle;
  };
  Placed locate(const ExactPoint2& p, bool is_start) const;
  /// The status and reason of a point known not to be in the closed free region.
  Placed refuse(const ExactPoint2& p, bool is_start) const;

 private:
  Scene scene_;  // with a workspace
  bool cspace_ = false;
  CSpace space_;  // the rotation and workspace the C-obstacles were built with
  std::vector<Region> blocked_;  // per obstacle its C-obstacle (for a robot; empty for a point)
  Region free_;
  std::unique_ptr<Boundary> outline_;
};

}  // namespace cspace::detail
