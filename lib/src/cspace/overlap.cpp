// SPDX-License-Identifier: MIT
// Overlap analysis: box broad phase over obstacles and C-obstacles, exact narrow phase.
#include <cspace/error.hpp>
#include <cspace/overlap.hpp>

#include "detail/cobstacle.hpp"

#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <set>

namespace cspace {
namespace {

using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;

// Adds to `pairs` every (i, j), i < j, whose bounding boxes meet (closed boxes: touching counts).
void candidate_pairs(const std::vector<Region>& regions, std::set<std::pair<std::size_t, std::size_t>>& pairs) {
  std::vector<Box> boxes;
  boxes.reserve(regions.size());
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const Box2 b = regions[i].bounding_box();
    boxes.emplace_back(CGAL::Bbox_2(b.min.x(), b.min.y(), b.max.x(), b.max.y()), i);
  }
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& x, const Box& y) {
    pairs.emplace(std::min(x.info(), y.info()), std::max(x.info(), y.info()));
  });
}

}  // namespace

bool PairOverlap::opens_at_some_heading() const {
  bool closed = false, open = false;
  for (std::size_t k = 0; k < cspace.size(); ++k) {
    if (closed_passage(k)) closed = true;
    else if (cspace[k].contact == Contact::disjoint) open = true;
  }
  return closed && open;
}

OverlapAnalysis analyse_overlaps(const Scene& scene, const Polygon& robot, const OverlapOptions& options) {
  if (options.thetas_degrees.empty()) throw InvalidArgument("overlap analysis needs at least one heading");
  if (!robot.vertices.empty()) validate(PolygonWithHoles{robot, {}}, "robot");
  OverlapAnalysis result;
  result.thetas_degrees = options.thetas_degrees;
  result.obstacle_count = scene.obstacles.size();

  std::vector<detail::CPolygonWithHoles> shapes;
  std::vector<Region> workspace;
  shapes.reserve(scene.obstacles.size());
  for (const Obstacle& o : scene.obstacles) {
    shapes.push_back(detail::oriented(detail::to_cgal(o.shape)));
    workspace.push_back(detail::make_region({shapes.back()}));
  }
  std::set<std::pair<std::size_t, std::size_t>> candidates;
  candidate_pairs(workspace, candidates);
  for (double theta : options.thetas_degrees) {
    const detail::RationalRotation rotation = detail::rational_rotation(theta);
    const detail::CPolygon reflected = detail::reflected_robot(robot, rotation);
    std::vector<Region> q;
    q.reserve(shapes.size());
    for (const auto& shape : shapes) q.push_back(detail::cobstacle_exact(shape, reflected));
    candidate_pairs(q, candidates);
    result.rotations.push_back(rotation.info);
    result.cobstacles.push_back(std::move(q));
  }
  result.candidate_pairs = candidates.size();

  for (const auto& [a, b] : candidates) {
    PairOverlap pair{a, b, relate(workspace[a], workspace[b]), {}};
    bool any = pair.workspace.contact != Contact::disjoint;
    for (const auto& q : result.cobstacles) {
      pair.cspace.push_back(relate(q[a], q[b]));
      any = any || pair.cspace.back().contact != Contact::disjoint;
    }
    if (any) result.pairs.push_back(std::move(pair));
  }
  return result;
}

}  // namespace cspace
