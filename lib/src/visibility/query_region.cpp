// SPDX-License-Identifier: MIT
// The free region the path engines query, and the exact placement of starts and goals.
#include "visibility/query_region.hpp"

#include "detail/region_impl.hpp"
#include "detail/scene_checks.hpp"
#include "detail/text.hpp"

namespace cspace::detail {

QueryRegion::QueryRegion(const Scene& scene, const std::optional<Polygon>& robot, double theta_degrees)
    : scene_(with_workspace(scene)), cspace_(robot && !robot->vertices.empty()) {
  // Each C-obstacle once, at one rotation: the free region and point location share them.
  space_ = build_cspace(scene_, cspace_ ? *robot : Polygon{}, theta_degrees, cspace_);
  // A point's obstacles are the scene's: tested again from the scene when a query is refused,
  // instead of held as exact polygons next to the free region (on a map of 10,000 rectangles
  // they were a third of the build's peak memory). A robot's C-obstacles are kept.
  if (cspace_) blocked_ = std::move(space_.blocked);
  space_.blocked = {};
  free_ = space_.free;
  outline_ = std::make_unique<Boundary>(free_);
}

QueryRegion::Placed QueryRegion::locate(const ExactPoint2& p, bool is_start) const {
  const CPoint q = to_cgal(p);
  const Location where = outline_->locate(q);
  if (!where.free()) return refuse(p, is_start);
  Placed placed;
  static_cast<ExactNode&>(placed.node) = make_node(q);
  placed.node.wedges = outline_->wedges_at(where);
  return placed;
}

QueryRegion::Placed QueryRegion::refuse(const ExactPoint2& p, bool is_start) const {
  const CPoint q = to_cgal(p);
  Placed placed;
  static_cast<ExactNode&>(placed.node) = make_node(q);
  const std::string name = std::string(is_start ? "start" : "goal") + " (" + p.x.to_string() + ", " + p.y.to_string() + ")";
  // Not in the free region: inside some obstacle (or C-obstacle), or beyond the workspace.
  for (std::size_t i = 0; i < scene_.obstacles.size(); ++i) {
    bool inside = false;
    if (cspace_) {
      for (const auto& poly : blocked_[i].impl().polygons) inside = inside || bounded_side(poly, q) == CGAL::ON_BOUNDED_SIDE;
    } else {
      inside = bounded_side(to_cgal(scene_.obstacles[i].shape), q) == CGAL::ON_BOUNDED_SIDE;
    }
    if (!inside) continue;
    placed.status = is_start ? PathStatus::start_blocked : PathStatus::goal_blocked;
    placed.obstacle = i;
    placed.reason = cspace_ ? name + " is inside the C-obstacle of " + detail::quoted(scene_.obstacles[i].name) +
                                  ": the robot there would overlap the obstacle"
                            : name + " is inside obstacle " + detail::quoted(scene_.obstacles[i].name);
    return placed;
  }
  // Outside every obstacle's interior yet not free: beyond the bounds or enclosures (for a
  // robot, where it would stick out of them), or in the free space's closure only where it has
  // no area (obstacles meeting along an edge; a robot that fits with zero clearance only).
  if (!space_.in_workspace(q)) {
    placed.status = is_start ? PathStatus::start_outside : PathStatus::goal_outside;
    placed.reason = name + (cspace_ ? " puts the robot outside the bounds or enclosures"
                                    : " is outside the free region (beyond the bounds or enclosures)");
  } else {
    placed.status = is_start ? PathStatus::start_blocked : PathStatus::goal_blocked;
    placed.reason = name + (cspace_ ? " puts the robot where it fits only with zero clearance (the free space has no area there)"
                                    : " is where obstacles meet along an edge, inside their union");
  }
  return placed;
}

}  // namespace cspace::detail
