// SPDX-License-Identifier: MIT
// Scene value functions and whole-scene validation.
#include <cspace/error.hpp>
#include <cspace/scene.hpp>

#include "detail/scene_checks.hpp"
#include "detail/text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

namespace cspace {

Pose2 Placement::to_pose() const {
  constexpr double kPi = 3.14159265358979323846;
  return {position.approx(), theta_degrees.to_double() * kPi / 180.0};
}

const Obstacle* Scene::find_obstacle(std::string_view name) const {
  auto it = std::find_if(obstacles.begin(), obstacles.end(),
                         [&](const Obstacle& o) { return o.name == name; });
  return it == obstacles.end() ? nullptr : &*it;
}

namespace {

void check_name(const std::string& name, const char* what) {
  const std::string problem = detail::name_problem(name);
  if (!problem.empty()) throw InvalidArgument(std::string(what) + " name " + detail::quoted(name) + " " + problem);
}

}  // namespace

PlacementProblem check_placement(const Scene& scene, const ExactPoint2& p, std::size_t* obstacle) {
  if (scene.bounds) {
    const ExactBox2& b = *scene.bounds;
    if (p.x < b.min.x || p.x > b.max.x || p.y < b.min.y || p.y > b.max.y) return PlacementProblem::outside_bounds;
  }
  if (!scene.enclosures.empty()) {
    const bool inside_any = std::any_of(scene.enclosures.begin(), scene.enclosures.end(),
                                        [&](const Polygon& e) { return locate_point(e, p) != PointSide::outside; });
    if (!inside_any) return PlacementProblem::outside_enclosures;
  }
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    // Quick rejection by the outer ring's box before the exact test.
    const ExactBox2 box = bounding_box(scene.obstacles[i].shape.outer);
    if (p.x <= box.min.x || p.x >= box.max.x || p.y <= box.min.y || p.y >= box.max.y) continue;
    if (locate_point(scene.obstacles[i].shape, p) != PointSide::inside) continue;
    if (obstacle) *obstacle = i;
    return PlacementProblem::inside_obstacle;
  }
  return PlacementProblem::none;
}

std::optional<std::string> detail::placement_error(const Scene& scene, const Placement& p,
                                                   const char* what) {
  std::size_t index = 0;
  const std::string where =
      std::string(what) + " (" + p.position.x.to_string() + ", " + p.position.y.to_string() + ")";
  switch (check_placement(scene, p.position, &index)) {
    case PlacementProblem::none:
      return std::nullopt;
    case PlacementProblem::outside_bounds:
      return where + " is outside the bounds";
    case PlacementProblem::outside_enclosures:
      return where + " is outside every enclosure";
    case PlacementProblem::inside_obstacle:
      return where + " is inside obstacle " + detail::quoted(scene.obstacles[index].name);
  }
  return std::nullopt;
}

void validate(const Scene& scene) {
  if (scene.bounds) {
    const ExactBox2& b = *scene.bounds;
    for (const Decimal* d : {&b.min.x, &b.min.y, &b.max.x, &b.max.y}) check_coordinate_range(*d);
    if (b.min.x >= b.max.x || b.min.y >= b.max.y) {
      throw InvalidArgument("bounds need xmin < xmax and ymin < ymax");
    }
  }
  for (const Polygon& e : scene.enclosures) validate(PolygonWithHoles{e, {}}, "enclosure");
  std::unordered_set<std::string> names;
  for (const Obstacle& o : scene.obstacles) {
    check_name(o.name, "obstacle");
    if (!names.insert(o.name).second) {
      throw InvalidArgument("duplicate obstacle name '" + o.name + "'");
    }
    validate(o.shape, o.name);
  }
  if (scene.robot) {
    check_name(scene.robot->name, "robot");
    if (!scene.robot->is_point()) validate(PolygonWithHoles{scene.robot->shape, {}}, scene.robot->name);
  }
  for (const auto& [placement, what] : {std::pair{&scene.start, "start"}, std::pair{&scene.goal, "goal"}}) {
    if (!*placement) continue;
    check_coordinate_range((*placement)->position.x);
    check_coordinate_range((*placement)->position.y);
    if (auto message = detail::placement_error(scene, **placement, what)) throw InvalidArgument(*message);
  }
  if (scene.chain) {
    const SceneChain& c = *scene.chain;
    check_name(c.name, "chain");
    check_coordinate_range(c.base.x);
    check_coordinate_range(c.base.y);
    if (c.lengths.empty()) throw InvalidArgument("chain '" + c.name + "' has no links");
    if (c.widths.size() != c.lengths.size()) throw InvalidArgument("chain '" + c.name + "': one width per link");
    for (std::size_t i = 0; i < c.lengths.size(); ++i) {
      if (c.lengths[i].sign() <= 0) throw InvalidArgument("chain link " + std::to_string(i + 1) + ": the length must be positive");
      if (c.widths[i].sign() < 0) throw InvalidArgument("chain link " + std::to_string(i + 1) + ": the width must not be negative");
    }
    for (const auto* angles : {&c.start_degrees, &c.goal_degrees}) {
      if (!angles->empty() && angles->size() != c.lengths.size()) {
        throw InvalidArgument("chain '" + c.name + "' has " + std::to_string(c.lengths.size()) + " links but " +
                              std::to_string(angles->size()) + " joint angles");
      }
    }
  }
}

Scene detail::with_workspace(const Scene& scene) {
  if (scene.bounds || !scene.enclosures.empty()) return scene;
  Scene s = scene;
  std::vector<ExactPoint2> points;
  for (const Obstacle& o : scene.obstacles) {
    points.insert(points.end(), o.shape.outer.vertices.begin(), o.shape.outer.vertices.end());
  }
  if (scene.start) points.push_back(scene.start->position);
  if (scene.goal) points.push_back(scene.goal->position);
  if (points.empty()) points.push_back({Decimal(0), Decimal(0)});
  ExactBox2 box{points[0], points[0]};
  for (const ExactPoint2& p : points) {
    box.min.x = std::min(box.min.x, p.x);
    box.min.y = std::min(box.min.y, p.y);
    box.max.x = std::max(box.max.x, p.x);
    box.max.y = std::max(box.max.y, p.y);
  }
  box.min = {box.min.x - Decimal(1), box.min.y - Decimal(1)};
  box.max = {box.max.x + Decimal(1), box.max.y + Decimal(1)};
  s.bounds = box;
  return s;
}

Box2 extent(const Scene& scene) {
  if (scene.bounds) return {scene.bounds->min.approx(), scene.bounds->max.approx()};
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Box2 box{{kInf, kInf}, {-kInf, -kInf}};
  auto grow = [&](const ExactPoint2& p) {
    box.min = box.min.cwiseMin(p.approx());
    box.max = box.max.cwiseMax(p.approx());
  };
  for (const Polygon& e : scene.enclosures) std::for_each(e.vertices.begin(), e.vertices.end(), grow);
  for (const Obstacle& o : scene.obstacles) {
    std::for_each(o.shape.outer.vertices.begin(), o.shape.outer.vertices.end(), grow);
  }
  if (scene.start) grow(scene.start->position);
  if (scene.goal) grow(scene.goal->position);
  if (!(box.min.x() <= box.max.x())) return {{0.0, 0.0}, {1.0, 1.0}};
  // A degenerate extent (a single point) still needs an area to draw.
  const Point2 pad = ((box.max - box.min).array() <= 0.0).select(Point2(0.5, 0.5), Point2(0, 0));
  return {box.min - pad, box.max + pad};
}

}  // namespace cspace
